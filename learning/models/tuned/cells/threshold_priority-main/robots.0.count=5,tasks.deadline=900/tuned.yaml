format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=4.656815202552153,aggregation_wait=1090
params:
  threshold: 4.656815202552153
  aggregation_wait: 1090
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=5,tasks.deadline=900/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 5.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  threshold: 4.656815202552153
  aggregation_wait: 1090.0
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
      mean: 6.125
      ci95: 0.941352557300095
    deadline_met_rate:
      mean: 0.08506124264613557
      ci95: 0.012971201265160577
    tasks_finished:
      mean: 72.0
      ci95: 0.8937439591181049
    objective:
      mean: 6.125
      ci95: 0.941352557300095
  default:
    on_time:
      mean: 6.625
      ci95: 1.7271182881734548
    deadline_met_rate:
      mean: 0.0933657500558909
      ci95: 0.024019391326829717
    tasks_finished:
      mean: 70.875
      ci95: 0.5357806816136153
    objective:
      mean: 6.625
      ci95: 1.7271182881734548
  difference:
    mean: -0.5
    ci95: 1.5480099461503192
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=900 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
