format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=36.90510072193202,steepness=5.344205847999921
params:
  threshold: 36.90510072193202
  steepness: 5.344205847999921
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=10,tasks.deadline=600/study.db
trial: 3
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 2.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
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
      mean: 2.75
      ci95: 1.5317999712271697
    deadline_met_rate:
      mean: 0.029007484336801177
      ci95: 0.01549424862520781
    tasks_finished:
      mean: 93.625
      ci95: 1.8926228572244082
    objective:
      mean: 2.75
      ci95: 1.5317999712271697
  default:
    on_time:
      mean: 0.25
      ci95: 0.3870024865375798
    deadline_met_rate:
      mean: 0.003067600120445649
      ci95: 0.004748794649053271
    tasks_finished:
      mean: 84.0
      ci95: 1.9984722470678753
    objective:
      mean: 0.25
      ci95: 0.3870024865375798
  difference:
    mean: 2.5
    ci95: 1.7307277347189511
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
