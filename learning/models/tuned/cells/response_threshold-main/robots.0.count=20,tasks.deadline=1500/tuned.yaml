format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=11.317597561385327,steepness=0.9569889950531487
params:
  threshold: 11.317597561385327
  steepness: 0.9569889950531487
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=20,tasks.deadline=1500/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 125.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  threshold: 11.317597561385327
  steepness: 0.9569889950531487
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
      mean: 116.0
      ci95: 16.074973360875095
    deadline_met_rate:
      mean: 0.9669698774395432
      ci95: 0.010583707835598987
    tasks_finished:
      mean: 119.875
      ci95: 16.152042277027988
    objective:
      mean: 116.0
      ci95: 16.074973360875095
  default:
    on_time:
      mean: 85.375
      ci95: 2.564651978614969
    deadline_met_rate:
      mean: 0.9540373838610507
      ci95: 0.021589039219854916
    tasks_finished:
      mean: 89.5
      ci95: 2.1892166605342256
    objective:
      mean: 85.375
      ci95: 2.564651978614969
  difference:
    mean: 30.625
    ci95: 15.43447882064192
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
