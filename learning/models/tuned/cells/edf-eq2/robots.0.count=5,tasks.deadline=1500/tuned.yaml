format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=299.07514264115616,serve_late=True
params:
  slack: 299.07514264115616
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=5,tasks.deadline=1500/study.db
trial: 15
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 55.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
values:
  slack: 299.07514264115616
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
      mean: 52.625
      ci95: 2.928205155477317
    deadline_met_rate:
      mean: 0.7543444462470257
      ci95: 0.03762785290121051
    tasks_finished:
      mean: 69.75
      ci95: 1.3953573089433062
    objective:
      mean: 52.625
      ci95: 2.928205155477317
  default:
    on_time:
      mean: 45.25
      ci95: 4.209856617832557
    deadline_met_rate:
      mean: 0.6542875574885612
      ci95: 0.05714100569720648
    tasks_finished:
      mean: 69.125
      ci95: 1.2980458010392135
    objective:
      mean: 45.25
      ci95: 4.209856617832557
  difference:
    mean: 7.375
    ci95: 3.3422170474191644
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=5 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
