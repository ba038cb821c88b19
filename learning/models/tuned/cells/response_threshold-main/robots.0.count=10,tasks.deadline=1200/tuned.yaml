format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=9.313138626600507,steepness=0.6503438238083348
params:
  threshold: 9.313138626600507
  steepness: 0.6503438238083348
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=10,tasks.deadline=1200/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 95.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
values:
  threshold: 9.313138626600507
  steepness: 0.6503438238083348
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
      mean: 91.375
      ci95: 3.628685774934162
    deadline_met_rate:
      mean: 0.8638447187849334
      ci95: 0.023079486956816886
    tasks_finished:
      mean: 105.75
      ci95: 2.267627632011465
    objective:
      mean: 91.375
      ci95: 3.628685774934162
  default:
    on_time:
      mean: 53.625
      ci95: 4.045055439799306
    deadline_met_rate:
      mean: 0.6377990752142781
      ci95: 0.038401528382278505
    tasks_finished:
      mean: 84.0
      ci95: 1.9984722470678753
    objective:
      mean: 53.625
      ci95: 4.045055439799306
  difference:
    mean: 37.75
    ci95: 5.090222976788408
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
