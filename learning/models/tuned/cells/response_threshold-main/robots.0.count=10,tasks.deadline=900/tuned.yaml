format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=107.16295704927559,steepness=5.863920247793146
params:
  threshold: 107.16295704927559
  steepness: 5.863920247793146
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=10,tasks.deadline=900/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 35.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 10
values:
  threshold: 107.16295704927559
  steepness: 5.863920247793146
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
      mean: 30.0
      ci95: 6.475790213105695
    deadline_met_rate:
      mean: 0.3310512801348029
      ci95: 0.06916508137299753
    tasks_finished:
      mean: 90.5
      ci95: 1.7307277347189511
    objective:
      mean: 30.0
      ci95: 6.475790213105695
  default:
    on_time:
      mean: 15.125
      ci95: 2.340751942812615
    deadline_met_rate:
      mean: 0.18030485049790962
      ci95: 0.02864700298575874
    tasks_finished:
      mean: 84.0
      ci95: 1.9984722470678753
    objective:
      mean: 15.125
      ci95: 2.340751942812615
  difference:
    mean: 14.875
    ci95: 5.9693382498523215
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
