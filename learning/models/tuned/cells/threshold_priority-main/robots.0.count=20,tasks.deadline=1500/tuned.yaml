format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=2.0894315242893313,aggregation_wait=1784
params:
  threshold: 2.0894315242893313
  aggregation_wait: 1784
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=20,tasks.deadline=1500/study.db
trial: 4
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 153.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  threshold: 2.0894315242893313
  aggregation_wait: 1784.0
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
      mean: 151.25
      ci95: 2.311239849859151
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 151.25
      ci95: 2.311239849859151
    objective:
      mean: 151.25
      ci95: 2.311239849859151
  default:
    on_time:
      mean: 135.125
      ci95: 23.799604111726097
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 135.125
      ci95: 23.799604111726097
    objective:
      mean: 135.125
      ci95: 23.799604111726097
  difference:
    mean: 16.125
    ci95: 24.124620868147577
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1500 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
