format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=77.99829235378512,serve_late=False
params:
  slack: 77.99829235378512
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=5,tasks.deadline=900/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 25.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  slack: 77.99829235378512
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
      mean: 14.375
      ci95: 5.544410002095069
    deadline_met_rate:
      mean: 0.39192314386760024
      ci95: 0.161443780890341
    tasks_finished:
      mean: 44.0
      ci95: 16.540300951844433
    objective:
      mean: 14.375
      ci95: 5.544410002095069
  default:
    on_time:
      mean: 3.125
      ci95: 1.0420360853878596
    deadline_met_rate:
      mean: 0.044218784931813096
      ci95: 0.014396656524768145
    tasks_finished:
      mean: 70.5
      ci95: 0.6319724141369244
    objective:
      mean: 3.125
      ci95: 1.0420360853878596
  difference:
    mean: 11.25
    ci95: 5.957827550957304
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
