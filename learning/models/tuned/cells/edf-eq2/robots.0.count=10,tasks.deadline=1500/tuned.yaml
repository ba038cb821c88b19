format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=292.63912154055896,serve_late=True
params:
  slack: 292.63912154055896
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=10,tasks.deadline=1500/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 85.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 10
values:
  slack: 292.63912154055896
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
      mean: 83.625
      ci95: 1.99534719082127
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 83.625
      ci95: 1.99534719082127
    objective:
      mean: 83.625
      ci95: 1.99534719082127
  default:
    on_time:
      mean: 71.75
      ci95: 2.17778464160988
    deadline_met_rate:
      mean: 0.9244333067364867
      ci95: 0.020810361271323567
    tasks_finished:
      mean: 77.625
      ci95: 1.9446634273835943
    objective:
      mean: 71.75
      ci95: 2.17778464160988
  difference:
    mean: 11.875
    ci95: 2.1167538419017693
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
