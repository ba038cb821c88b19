format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=41.55487389790502,steepness=7.188297505865599
params:
  threshold: 41.55487389790502
  steepness: 7.188297505865599
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=5,tasks.deadline=900/study.db
trial: 4
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 1.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  threshold: 41.55487389790502
  steepness: 7.188297505865599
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
      mean: 2.0
      ci95: 1.182312125796392
    deadline_met_rate:
      mean: 0.030720852012829626
      ci95: 0.017887450094330366
    tasks_finished:
      mean: 64.75
      ci95: 0.9739348997989417
    objective:
      mean: 2.0
      ci95: 1.182312125796392
  default:
    on_time:
      mean: 1.0
      ci95: 1.0946083302671128
    deadline_met_rate:
      mean: 0.014791338339359104
      ci95: 0.016338820754839927
    tasks_finished:
      mean: 67.125
      ci95: 1.3728137046630033
    objective:
      mean: 1.0
      ci95: 1.0946083302671128
  difference:
    mean: 1.0
    ci95: 1.9478697995978833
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
