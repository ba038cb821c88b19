format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=298.17082948376014,serve_late=True
params:
  slack: 298.17082948376014
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=20,tasks.deadline=1200/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 93.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 20
values:
  slack: 298.17082948376014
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
      mean: 93.125
      ci95: 1.575976258087551
    deadline_met_rate:
      mean: 0.9908297078381438
      ci95: 0.011815888429635163
    tasks_finished:
      mean: 94.0
      ci95: 1.7874879182362098
    objective:
      mean: 93.125
      ci95: 1.575976258087551
  default:
    on_time:
      mean: 48.0
      ci95: 5.826497767918087
    deadline_met_rate:
      mean: 0.5886219391587703
      ci95: 0.06915908971538245
    tasks_finished:
      mean: 81.5
      ci95: 1.7874879182362098
    objective:
      mean: 48.0
      ci95: 5.826497767918087
  difference:
    mean: 45.125
    ci95: 6.294989314006062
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
