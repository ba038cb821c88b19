format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=293.5179781480141,serve_late=True
params:
  slack: 293.5179781480141
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=20,tasks.deadline=1500/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 83.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  slack: 293.5179781480141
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
      mean: 81.625
      ci95: 2.1402088940716544
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 81.625
      ci95: 2.1402088940716544
    objective:
      mean: 81.625
      ci95: 2.1402088940716544
  default:
    on_time:
      mean: 68.125
      ci95: 4.106301246418426
    deadline_met_rate:
      mean: 0.8985894519756022
      ci95: 0.025591429809547317
    tasks_finished:
      mean: 75.75
      ci95: 2.9218046993968243
    objective:
      mean: 68.125
      ci95: 4.106301246418426
  difference:
    mean: 13.5
    ci95: 3.4614554694379023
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
