format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=3.584307785884157,aggregation_wait=1431
params:
  threshold: 3.584307785884157
  aggregation_wait: 1431
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=5,tasks.deadline=600/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 1.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 5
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
      mean: 0.75
      ci95: 0.591156062898196
    deadline_met_rate:
      mean: 0.010589958835136422
      ci95: 0.008336308738386748
    tasks_finished:
      mean: 70.625
      ci95: 0.7658999856135849
    objective:
      mean: 0.75
      ci95: 0.591156062898196
  default:
    on_time:
      mean: 0.375
      ci95: 0.4326819336797378
    deadline_met_rate:
      mean: 0.005306841046277666
      ci95: 0.0061233513714228915
    tasks_finished:
      mean: 70.875
      ci95: 0.5357806816136153
    objective:
      mean: 0.375
      ci95: 0.4326819336797378
  difference:
    mean: 0.375
    ci95: 0.6220194706340495
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
