format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=2.0894315242893313,aggregation_wait=1784
params:
  threshold: 2.0894315242893313
  aggregation_wait: 1784
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=20,tasks.deadline=600/study.db
trial: 4
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 72.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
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
      mean: 70.875
      ci95: 6.389448948081569
    deadline_met_rate:
      mean: 0.46809122119225816
      ci95: 0.03704643977377753
    tasks_finished:
      mean: 151.25
      ci95: 2.311239849859151
    objective:
      mean: 70.875
      ci95: 6.389448948081569
  default:
    on_time:
      mean: 48.125
      ci95: 8.329548656115133
    deadline_met_rate:
      mean: 0.36546258966096035
      ci95: 0.060784950914235386
    tasks_finished:
      mean: 135.125
      ci95: 23.799604111726097
    objective:
      mean: 48.125
      ci95: 8.329548656115133
  difference:
    mean: 22.75
    ci95: 10.128824381022445
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
