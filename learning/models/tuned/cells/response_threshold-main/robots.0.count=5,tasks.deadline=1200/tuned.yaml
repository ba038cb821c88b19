format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=169.6694483456356,steepness=4.586623872476727
params:
  threshold: 169.6694483456356
  steepness: 4.586623872476727
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=5,tasks.deadline=1200/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 16.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  threshold: 169.6694483456356
  steepness: 4.586623872476727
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
      mean: 17.75
      ci95: 7.076256952184736
    deadline_met_rate:
      mean: 0.2744891826923077
      ci95: 0.11056733526282637
    tasks_finished:
      mean: 64.75
      ci95: 0.7410533427603724
    objective:
      mean: 17.75
      ci95: 7.076256952184736
  default:
    on_time:
      mean: 18.5
      ci95: 5.03599145120485
    deadline_met_rate:
      mean: 0.27627838039096964
      ci95: 0.0772227539021937
    tasks_finished:
      mean: 67.125
      ci95: 1.3728137046630033
    objective:
      mean: 18.5
      ci95: 5.03599145120485
  difference:
    mean: -0.75
    ci95: 8.028164249292903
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
