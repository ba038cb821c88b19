format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=164.64405117819743,serve_late=True
params:
  slack: 164.64405117819743
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=5,tasks.deadline=900/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 11.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  slack: 164.64405117819743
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
      mean: 5.875
      ci95: 1.575976258087551
    deadline_met_rate:
      mean: 0.08493628088465646
      ci95: 0.02228723939311171
    tasks_finished:
      mean: 69.125
      ci95: 1.0420360853878596
    objective:
      mean: 5.875
      ci95: 1.575976258087551
  default:
    on_time:
      mean: 1.75
      ci95: 1.3953573089433062
    deadline_met_rate:
      mean: 0.024958707468692755
      ci95: 0.01967443334399649
    tasks_finished:
      mean: 69.5
      ci95: 1.3406159386771574
    objective:
      mean: 1.75
      ci95: 1.3953573089433062
  difference:
    mean: 4.125
    ci95: 2.3830262742773227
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
