format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=292.46396339622606,serve_late=True,improved=False
params:
  slack: 292.46396339622606
  serve_late: true
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=10,tasks.deadline=600/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 11.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
values:
  slack: 292.46396339622606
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
      mean: 12.375
      ci95: 4.308028985315122
    deadline_met_rate:
      mean: 0.13076390291128892
      ci95: 0.06742227183978568
    tasks_finished:
      mean: 101.25
      ci95: 12.349766186869743
    objective:
      mean: 12.375
      ci95: 4.308028985315122
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 111.75
      ci95: 1.3953573089433062
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 12.375
    ci95: 4.308028985315122
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
