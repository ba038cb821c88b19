format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=131.27616337880775,serve_late=False
params:
  slack: 131.27616337880775
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=10,tasks.deadline=900/study.db
trial: 3
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 96.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 10
values:
  slack: 131.27616337880775
  serve_late: false
trials_finished: 16
heldout_seeds:
- 4000000
- 4000001
- 4000002
- 4000003
- 4000004
- 4000005
- 4000006
- 4000007
heldout:
  tuned:
    on_time:
      mean: 88.5
      ci95: 6.288046126641818
    deadline_met_rate:
      mean: 0.7440990839641757
      ci95: 0.04692585575144477
    tasks_finished:
      mean: 118.875
      ci95: 1.511293022527601
    objective:
      mean: 88.5
      ci95: 6.288046126641818
  default:
    on_time:
      mean: 91.625
      ci95: 6.790947199190175
    deadline_met_rate:
      mean: 0.7742077024731007
      ci95: 0.04817067672762151
    tasks_finished:
      mean: 118.25
      ci95: 1.8289023982779093
    objective:
      mean: 91.625
      ci95: 6.790947199190175
  difference:
    mean: -3.125
    ci95: 4.249691438566767
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=900 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
