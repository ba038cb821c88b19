format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=293.5855026698292,serve_late=True,improved=False
params:
  slack: 293.5855026698292
  serve_late: true
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=10,tasks.deadline=1200/study.db
trial: 5
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 100.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
values:
  slack: 293.5855026698292
  serve_late: true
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
      mean: 97.875
      ci95: 1.575976258087551
    deadline_met_rate:
      mean: 0.9974868660335421
      ci95: 0.00389094576448996
    tasks_finished:
      mean: 98.125
      ci95: 1.697966518599731
    objective:
      mean: 97.875
      ci95: 1.575976258087551
  default:
    on_time:
      mean: 57.125
      ci95: 5.370603680522247
    deadline_met_rate:
      mean: 0.6831420105843125
      ci95: 0.05302391052313632
    tasks_finished:
      mean: 83.5
      ci95: 2.1892166605342256
    objective:
      mean: 57.125
      ci95: 5.370603680522247
  difference:
    mean: 40.75
    ci95: 6.2999440485897535
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
