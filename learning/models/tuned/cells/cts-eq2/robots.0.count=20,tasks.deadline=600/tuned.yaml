format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=183.01529696230884,serve_late=False
params:
  slack: 183.01529696230884
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=20,tasks.deadline=600/study.db
trial: 15
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 70.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 20
values:
  slack: 183.01529696230884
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
      mean: 71.125
      ci95: 6.724458217185324
    deadline_met_rate:
      mean: 0.491303592029172
      ci95: 0.04271138206003951
    tasks_finished:
      mean: 145.0
      ci95: 8.502319267919752
    objective:
      mean: 71.125
      ci95: 6.724458217185324
  default:
    on_time:
      mean: 45.375
      ci95: 7.816268695535986
    deadline_met_rate:
      mean: 0.33727332102052276
      ci95: 0.05623900938955884
    tasks_finished:
      mean: 138.25
      ci95: 24.80743294105583
    objective:
      mean: 45.375
      ci95: 7.816268695535986
  difference:
    mean: 25.75
    ci95: 11.879988830036615
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
