format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=298.2167468206731,serve_late=True
params:
  slack: 298.2167468206731
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=10,tasks.deadline=1200/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 100.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
values:
  slack: 298.2167468206731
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
      mean: 98.5
      ci95: 2.3220149192254786
    deadline_met_rate:
      mean: 0.9987244897959184
      ci95: 0.003016102361725493
    tasks_finished:
      mean: 98.625
      ci95: 2.275868583334392
    objective:
      mean: 98.5
      ci95: 2.3220149192254786
  default:
    on_time:
      mean: 55.0
      ci95: 5.67016976328921
    deadline_met_rate:
      mean: 0.6560547277813402
      ci95: 0.05963002766597184
    tasks_finished:
      mean: 83.75
      ci95: 2.3960840502384304
    objective:
      mean: 55.0
      ci95: 5.67016976328921
  difference:
    mean: 43.5
    ci95: 7.301948312109036
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
