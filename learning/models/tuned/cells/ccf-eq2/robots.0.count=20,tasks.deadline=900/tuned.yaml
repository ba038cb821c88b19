format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=295.76715262825445,serve_late=True
params:
  slack: 295.76715262825445
  serve_late: true
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=20,tasks.deadline=900/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 156.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 20
values:
  slack: 295.76715262825445
  serve_late: true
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
      mean: 154.25
      ci95: 2.4373988885535396
    deadline_met_rate:
      mean: 0.9911418157933178
      ci95: 0.0028466165084956277
    tasks_finished:
      mean: 155.625
      ci95: 2.2315652001439403
    objective:
      mean: 154.25
      ci95: 2.4373988885535396
  default:
    on_time:
      mean: 149.5
      ci95: 3.128103856913367
    deadline_met_rate:
      mean: 0.980219894696795
      ci95: 0.007436182714832484
    tasks_finished:
      mean: 152.5
      ci95: 2.1892166605342256
    objective:
      mean: 149.5
      ci95: 3.128103856913367
  difference:
    mean: 4.75
    ci95: 3.4542365763469096
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=900 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
