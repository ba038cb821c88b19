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
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=5,tasks.deadline=1500/study.db
trial: 5
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 54.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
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
      mean: 53.375
      ci95: 2.6789034080680763
    deadline_met_rate:
      mean: 0.7595419401175452
      ci95: 0.031961715900772354
    tasks_finished:
      mean: 70.25
      ci95: 1.0715613632272305
    objective:
      mean: 53.375
      ci95: 2.6789034080680763
  default:
    on_time:
      mean: 47.625
      ci95: 3.157886539343857
    deadline_met_rate:
      mean: 0.6851395621686842
      ci95: 0.04215139307175577
    tasks_finished:
      mean: 69.5
      ci95: 1.4131332779148122
    objective:
      mean: 47.625
      ci95: 3.157886539343857
  difference:
    mean: 5.75
    ci95: 2.8526397545409266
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
