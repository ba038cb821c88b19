format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=164.64405117819743,serve_late=True,improved=False
params:
  slack: 164.64405117819743
  serve_late: true
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=5,tasks.deadline=900/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 10.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  slack: 164.64405117819743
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
      mean: 7.875
      ci95: 2.3830262742773227
    deadline_met_rate:
      mean: 0.11345170612047545
      ci95: 0.033524167528059624
    tasks_finished:
      mean: 69.25
      ci95: 0.9739348997989417
    objective:
      mean: 7.875
      ci95: 2.3830262742773227
  default:
    on_time:
      mean: 2.375
      ci95: 1.2589978628012124
    deadline_met_rate:
      mean: 0.03398464458247067
      ci95: 0.018074461892198336
    tasks_finished:
      mean: 69.875
      ci95: 0.8285228246828222
    objective:
      mean: 2.375
      ci95: 1.2589978628012124
  difference:
    mean: 5.5
    ci95: 2.997708370601813
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=900 --grid robots.0.count=5 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
