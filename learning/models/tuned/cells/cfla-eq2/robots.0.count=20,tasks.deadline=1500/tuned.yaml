format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=193.76823391999685,serve_late=False,improved=False
params:
  slack: 193.76823391999685
  serve_late: false
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=20,tasks.deadline=1500/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 83.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  slack: 193.76823391999685
  serve_late: false
  improved: false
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
      mean: 82.0
      ci95: 2.278608943849444
    deadline_met_rate:
      mean: 0.9954080096356519
      ci95: 0.007600823312000893
    tasks_finished:
      mean: 82.375
      ci95: 2.0930359634149593
    objective:
      mean: 82.0
      ci95: 2.278608943849444
  default:
    on_time:
      mean: 67.25
      ci95: 4.551737166668784
    deadline_met_rate:
      mean: 0.8870975941460251
      ci95: 0.036603464440570325
    tasks_finished:
      mean: 75.75
      ci95: 2.9557803144909798
    objective:
      mean: 67.25
      ci95: 4.551737166668784
  difference:
    mean: 14.75
    ci95: 3.650974156054518
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
