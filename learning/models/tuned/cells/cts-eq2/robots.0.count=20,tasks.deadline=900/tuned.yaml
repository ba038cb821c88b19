format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=292.04330595199076,serve_late=False
params:
  slack: 292.04330595199076
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=20,tasks.deadline=900/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 147.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 20
values:
  slack: 292.04330595199076
  serve_late: false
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
      mean: 147.5
      ci95: 2.488077882536198
    deadline_met_rate:
      mean: 0.9907586502178491
      ci95: 0.009352642825743808
    tasks_finished:
      mean: 148.875
      ci95: 2.020212289581431
    objective:
      mean: 147.5
      ci95: 2.488077882536198
  default:
    on_time:
      mean: 132.375
      ci95: 1.8391103048956186
    deadline_met_rate:
      mean: 0.9769429569480139
      ci95: 0.007757792243011176
    tasks_finished:
      mean: 135.5
      ci95: 1.6112198358682592
    objective:
      mean: 132.375
      ci95: 1.8391103048956186
  difference:
    mean: 15.125
    ci95: 2.2538257531475185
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
