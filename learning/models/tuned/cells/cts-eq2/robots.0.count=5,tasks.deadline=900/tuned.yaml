format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=296.85583281208335,serve_late=False
params:
  slack: 296.85583281208335
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=5,tasks.deadline=900/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 21.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  slack: 296.85583281208335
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
      mean: 17.125
      ci95: 10.48424426155456
    deadline_met_rate:
      mean: 0.683505453356712
      ci95: 0.14576270438823472
    tasks_finished:
      mean: 25.0
      ci95: 12.33560940447005
    objective:
      mean: 17.125
      ci95: 10.48424426155456
  default:
    on_time:
      mean: 2.5
      ci95: 1.4821066855207448
    deadline_met_rate:
      mean: 0.035520915347155395
      ci95: 0.02064637793062392
    tasks_finished:
      mean: 70.25
      ci95: 0.8653638673594756
    objective:
      mean: 2.5
      ci95: 1.4821066855207448
  difference:
    mean: 14.625
    ci95: 10.402979088893815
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
