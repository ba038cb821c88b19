format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=294.1067059043558,serve_late=True,improved=True
params:
  slack: 294.1067059043558
  serve_late: true
  improved: true
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=20,tasks.deadline=900/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 108.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 20
values:
  slack: 294.1067059043558
  serve_late: true
  improved: true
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
      mean: 109.375
      ci95: 5.171710640497139
    deadline_met_rate:
      mean: 0.9304773302451114
      ci95: 0.027430666858106217
    tasks_finished:
      mean: 117.5
      ci95: 3.432488805631643
    objective:
      mean: 109.375
      ci95: 5.171710640497139
  default:
    on_time:
      mean: 6.75
      ci95: 1.88270511460019
    deadline_met_rate:
      mean: 0.07209205616498826
      ci95: 0.02039574444979491
    tasks_finished:
      mean: 93.875
      ci95: 2.2090803424583614
    objective:
      mean: 6.75
      ci95: 1.88270511460019
  difference:
    mean: 102.625
    ci95: 6.239227474779864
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
