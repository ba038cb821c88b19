format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=285.299690826031,serve_late=True
params:
  slack: 285.299690826031
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=10,tasks.deadline=600/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 12.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
values:
  slack: 285.299690826031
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
      mean: 8.75
      ci95: 2.0355987440767382
    deadline_met_rate:
      mean: 0.0827353115088964
      ci95: 0.01916364345938091
    tasks_finished:
      mean: 105.75
      ci95: 1.0715613632272305
    objective:
      mean: 8.75
      ci95: 2.0355987440767382
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 111.0
      ci95: 1.4821066855207448
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 8.75
    ci95: 2.0355987440767382
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
