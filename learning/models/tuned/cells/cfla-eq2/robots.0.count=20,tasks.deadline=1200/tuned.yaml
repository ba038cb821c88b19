format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=293.5855026698292,serve_late=True,improved=False
params:
  slack: 293.5855026698292
  serve_late: true
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=20,tasks.deadline=1200/study.db
trial: 5
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 93.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 20
values:
  slack: 293.5855026698292
  serve_late: true
  improved: false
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
      mean: 92.5
      ci95: 1.6112198358682592
    deadline_met_rate:
      mean: 0.9920188675609004
      ci95: 0.007889388641806152
    tasks_finished:
      mean: 93.25
      ci95: 1.7162444028158215
    objective:
      mean: 92.5
      ci95: 1.6112198358682592
  default:
    on_time:
      mean: 47.625
      ci95: 5.633733673320649
    deadline_met_rate:
      mean: 0.5873559397521275
      ci95: 0.06500589664731349
    tasks_finished:
      mean: 81.0
      ci95: 1.9478697995978833
    objective:
      mean: 47.625
      ci95: 5.633733673320649
  difference:
    mean: 44.875
    ci95: 6.574297882931757
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
