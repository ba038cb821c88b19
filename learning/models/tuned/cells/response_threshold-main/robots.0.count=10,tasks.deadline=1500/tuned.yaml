format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=11.317597561385327,steepness=0.9569889950531487
params:
  threshold: 11.317597561385327
  steepness: 0.9569889950531487
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=10,tasks.deadline=1500/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 104.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 10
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
      mean: 102.625
      ci95: 4.142614123414111
    deadline_met_rate:
      mean: 0.9747836212223004
      ci95: 0.016982726961523413
    tasks_finished:
      mean: 105.25
      ci95: 3.151952516175102
    objective:
      mean: 102.625
      ci95: 4.142614123414111
  default:
    on_time:
      mean: 80.125
      ci95: 3.8033373677544313
    deadline_met_rate:
      mean: 0.9533114527914375
      ci95: 0.02592698627332728
    tasks_finished:
      mean: 84.0
      ci95: 1.9984722470678753
    objective:
      mean: 80.125
      ci95: 3.8033373677544313
  difference:
    mean: 22.5
    ci95: 4.579075173228515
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
