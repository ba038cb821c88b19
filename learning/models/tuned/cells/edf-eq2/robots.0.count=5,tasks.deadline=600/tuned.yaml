format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=131.27616337880775,serve_late=False
params:
  slack: 131.27616337880775
  serve_late: false
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=5,tasks.deadline=600/study.db
trial: 3
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 1.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 5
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
      mean: 1.125
      ci95: 0.8285228246828222
    deadline_met_rate:
      mean: 0.3194444444444444
      ci95: 0.27053747216637264
    tasks_finished:
      mean: 4.125
      ci95: 2.841680667716971
    objective:
      mean: 1.125
      ci95: 0.8285228246828222
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 68.875
      ci95: 0.8285228246828222
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 1.125
    ci95: 0.8285228246828222
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=5 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
