format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=285.14396786453426,serve_late=True
params:
  slack: 285.14396786453426
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=5,tasks.deadline=1200/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 38.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  slack: 285.14396786453426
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
      mean: 36.625
      ci95: 3.371959275877202
    deadline_met_rate:
      mean: 0.5319454176868671
      ci95: 0.04981723542685125
    tasks_finished:
      mean: 68.875
      ci95: 0.8285228246828222
    objective:
      mean: 36.625
      ci95: 3.371959275877202
  default:
    on_time:
      mean: 18.75
      ci95: 4.971136948096933
    deadline_met_rate:
      mean: 0.26816334923436613
      ci95: 0.06922743709987952
    tasks_finished:
      mean: 69.75
      ci95: 1.0715613632272305
    objective:
      mean: 18.75
      ci95: 4.971136948096933
  difference:
    mean: 17.875
    ci95: 5.295715780588965
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=5 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
