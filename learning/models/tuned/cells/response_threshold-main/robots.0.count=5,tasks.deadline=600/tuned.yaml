format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=1.8313031755929194,steepness=1.1534697477615552
params:
  threshold: 1.8313031755929194
  steepness: 1.1534697477615552
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=5,tasks.deadline=600/study.db
trial: 8
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 0.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 5
values:
  threshold: 1.8313031755929194
  steepness: 1.1534697477615552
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
      mean: 0.5
      ci95: 0.6319724141369244
    deadline_met_rate:
      mean: 0.007752403846153846
      ci95: 0.00976100107622752
    tasks_finished:
      mean: 64.125
      ci95: 0.6976786544716531
    objective:
      mean: 0.5
      ci95: 0.6319724141369244
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 67.125
      ci95: 1.3728137046630033
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 0.5
    ci95: 0.6319724141369244
    paired: true
command: mrta tune-grid --policy response_threshold --grid tasks.deadline=600,900,1200,1500
  --grid robots.0.count=5,10,20 --train-seeds tuning:0-3 --heldout-seeds selection:0-7
  --trials 16 --objective on_time --out learning/models/tuned/cells --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
