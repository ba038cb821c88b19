format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=13.843130546056933,aggregation_wait=1023
params:
  threshold: 13.843130546056933
  aggregation_wait: 1023
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=5,tasks.deadline=1200/study.db
trial: 15
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 39.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  threshold: 13.843130546056933
  aggregation_wait: 1023.0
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
      mean: 38.75
      ci95: 3.3664026240228213
    deadline_met_rate:
      mean: 0.5226512482652081
      ci95: 0.042188059396951076
    tasks_finished:
      mean: 74.125
      ci95: 2.2538257531475185
    objective:
      mean: 38.75
      ci95: 3.3664026240228213
  default:
    on_time:
      mean: 29.625
      ci95: 3.51689951359851
    deadline_met_rate:
      mean: 0.4178298960429242
      ci95: 0.04847835514074836
    tasks_finished:
      mean: 70.875
      ci95: 0.5357806816136153
    objective:
      mean: 29.625
      ci95: 3.51689951359851
  difference:
    mean: 9.125
    ci95: 3.6149015436318632
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1200 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
