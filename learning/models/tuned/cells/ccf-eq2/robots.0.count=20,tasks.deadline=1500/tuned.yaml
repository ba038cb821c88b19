format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=131.27616337880775,serve_late=False
params:
  slack: 131.27616337880775
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=20,tasks.deadline=1500/study.db
trial: 3
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 154.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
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
      mean: 150.375
      ci95: 2.564651978614969
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 150.375
      ci95: 2.564651978614969
    objective:
      mean: 150.375
      ci95: 2.564651978614969
  default:
    on_time:
      mean: 150.375
      ci95: 1.8391103048956186
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 150.375
      ci95: 1.8391103048956186
    objective:
      mean: 150.375
      ci95: 1.8391103048956186
  difference:
    mean: 0.0
    ci95: 3.6850007457016583
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
