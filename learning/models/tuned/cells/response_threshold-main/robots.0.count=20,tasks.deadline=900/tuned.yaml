format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=11.317597561385327,steepness=0.9569889950531487
params:
  threshold: 11.317597561385327
  steepness: 0.9569889950531487
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/response_threshold-main/robots.0.count=20,tasks.deadline=900/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 101.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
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
      mean: 93.0
      ci95: 11.856853484165958
    deadline_met_rate:
      mean: 0.7780779995081375
      ci95: 0.025020081625183523
    tasks_finished:
      mean: 119.875
      ci95: 16.152042277027988
    objective:
      mean: 93.0
      ci95: 11.856853484165958
  default:
    on_time:
      mean: 25.875
      ci95: 5.782418085358814
    deadline_met_rate:
      mean: 0.2875054616619362
      ci95: 0.05779370075520364
    tasks_finished:
      mean: 89.5
      ci95: 2.1892166605342256
    objective:
      mean: 25.875
      ci95: 5.782418085358814
  difference:
    mean: 67.125
    ci95: 11.104004397767792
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
