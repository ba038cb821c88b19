format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=230.68911511118097,serve_late=True,improved=True
params:
  slack: 230.68911511118097
  serve_late: true
  improved: true
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=20,tasks.deadline=600/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 48.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 20
values:
  slack: 230.68911511118097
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
      mean: 38.875
      ci95: 9.505225418508873
    deadline_met_rate:
      mean: 0.31778765660171604
      ci95: 0.043626042519265565
    tasks_finished:
      mean: 124.625
      ci95: 31.095154095430605
    objective:
      mean: 38.875
      ci95: 9.505225418508873
  default:
    on_time:
      mean: 0.0
      ci95: 0.0
    deadline_met_rate:
      mean: 0.0
      ci95: 0.0
    tasks_finished:
      mean: 119.375
      ci95: 2.2315652001439403
    objective:
      mean: 0.0
      ci95: 0.0
  difference:
    mean: 38.875
    ci95: 9.505225418508873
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
