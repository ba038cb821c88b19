format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=1.8313031755929194,steepness=1.1534697477615552
params:
  threshold: 1.8313031755929194
  steepness: 1.1534697477615552
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=20,tasks.deadline=1200/study.db
trial: 8
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 114.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 20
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
      mean: 110.375
      ci95: 3.8941374031176403
    deadline_met_rate:
      mean: 0.9377592405634132
      ci95: 0.024808739193306492
    tasks_finished:
      mean: 117.75
      ci95: 4.0895500867617995
    objective:
      mean: 110.375
      ci95: 3.8941374031176403
  default:
    on_time:
      mean: 62.25
      ci95: 6.155651380668517
    deadline_met_rate:
      mean: 0.6944406879100847
      ci95: 0.056559483708798534
    tasks_finished:
      mean: 89.5
      ci95: 2.1892166605342256
    objective:
      mean: 62.25
      ci95: 6.155651380668517
  difference:
    mean: 48.125
    ci95: 6.15058040906834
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
