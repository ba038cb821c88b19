format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=3.584307785884157,aggregation_wait=1431
params:
  threshold: 3.584307785884157
  aggregation_wait: 1431
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=10,tasks.deadline=1200/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 118.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
values:
  threshold: 3.584307785884157
  aggregation_wait: 1431.0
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
      mean: 117.625
      ci95: 0.992971258492884
    deadline_met_rate:
      mean: 0.9958156779661017
      ci95: 0.005277747817283804
    tasks_finished:
      mean: 118.125
      ci95: 1.2980458010392135
    objective:
      mean: 117.625
      ci95: 0.992971258492884
  default:
    on_time:
      mean: 117.875
      ci95: 1.2980458010392135
    deadline_met_rate:
      mean: 0.9905635808042226
      ci95: 0.01024267646631458
    tasks_finished:
      mean: 119.0
      ci95: 0.7740049730751596
    objective:
      mean: 117.875
      ci95: 1.2980458010392135
  difference:
    mean: -0.25
    ci95: 1.595652129371118
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1200 --grid robots.0.count=10 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
