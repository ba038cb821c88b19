format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=4.656815202552153,aggregation_wait=1090
params:
  threshold: 4.656815202552153
  aggregation_wait: 1090
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=10,tasks.deadline=1500/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 119.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 10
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
      mean: 120.5
      ci95: 0.9992361235339376
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 120.5
      ci95: 0.9992361235339376
    objective:
      mean: 120.5
      ci95: 0.9992361235339376
  default:
    on_time:
      mean: 118.875
      ci95: 0.8285228246828222
    deadline_met_rate:
      mean: 0.9989495798319328
      ci95: 0.002483849003773924
    tasks_finished:
      mean: 119.0
      ci95: 0.7740049730751596
    objective:
      mean: 118.875
      ci95: 0.8285228246828222
  difference:
    mean: 1.625
    ci95: 0.8867340943472939
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1500 --grid robots.0.count=10 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
