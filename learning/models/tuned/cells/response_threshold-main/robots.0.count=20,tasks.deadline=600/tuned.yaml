format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=36.90510072193202,steepness=5.344205847999921
params:
  threshold: 36.90510072193202
  steepness: 5.344205847999921
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=20,tasks.deadline=600/study.db
trial: 3
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 32.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 20
values:
  threshold: 36.90510072193202
  steepness: 5.344205847999921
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
      mean: 34.25
      ci95: 8.53455288755397
    deadline_met_rate:
      mean: 0.29259641424128113
      ci95: 0.07061982165930264
    tasks_finished:
      mean: 116.75
      ci95: 3.055441206418064
    objective:
      mean: 34.25
      ci95: 8.53455288755397
  default:
    on_time:
      mean: 1.25
      ci95: 0.7410533427603724
    deadline_met_rate:
      mean: 0.013883437240366085
      ci95: 0.008217483976169575
    tasks_finished:
      mean: 89.5
      ci95: 2.1892166605342256
    objective:
      mean: 1.25
      ci95: 0.7410533427603724
  difference:
    mean: 33.0
    ci95: 8.372143853659837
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
