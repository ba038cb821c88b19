format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=255.70608640070952,serve_late=True
params:
  slack: 255.70608640070952
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=20,tasks.deadline=600/study.db
trial: 11
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 40.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 20
values:
  slack: 255.70608640070952
  serve_late: true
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
      mean: 41.75
      ci95: 10.168178873626035
    deadline_met_rate:
      mean: 0.3207027189496277
      ci95: 0.05358141702991251
    tasks_finished:
      mean: 131.0
      ci95: 22.82549283135204
    objective:
      mean: 41.75
      ci95: 10.168178873626035
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 119.125
      ci95: 2.020212289581431
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 41.75
    ci95: 10.168178873626035
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
