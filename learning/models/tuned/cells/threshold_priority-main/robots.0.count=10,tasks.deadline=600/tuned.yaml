format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=3.9348589669860985,aggregation_wait=1852
params:
  threshold: 3.9348589669860985
  aggregation_wait: 1852
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=10,tasks.deadline=600/study.db
trial: 7
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 15.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
values:
  threshold: 3.9348589669860985
  aggregation_wait: 1852.0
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
      mean: 15.625
      ci95: 2.788477571741224
    deadline_met_rate:
      mean: 0.13152215944095985
      ci95: 0.023079244700519697
    tasks_finished:
      mean: 118.75
      ci95: 1.1610074596127393
    objective:
      mean: 15.625
      ci95: 2.788477571741224
  default:
    on_time:
      mean: 15.625
      ci95: 3.0615622967733387
    deadline_met_rate:
      mean: 0.1312917799140948
      ci95: 0.02571267649428541
    tasks_finished:
      mean: 119.0
      ci95: 0.7740049730751596
    objective:
      mean: 15.625
      ci95: 3.0615622967733387
  difference:
    mean: 0.0
    ci95: 2.7182161331019956
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=10 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
