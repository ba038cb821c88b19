format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=295.61584500502863,serve_late=True
params:
  slack: 295.61584500502863
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=20,tasks.deadline=900/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 111.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 20
values:
  slack: 295.61584500502863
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
      mean: 107.75
      ci95: 5.576955143482448
    deadline_met_rate:
      mean: 0.9053155036123158
      ci95: 0.043698745185465994
    tasks_finished:
      mean: 119.0
      ci95: 1.182312125796392
    objective:
      mean: 107.75
      ci95: 5.576955143482448
  default:
    on_time:
      mean: 6.75
      ci95: 2.17778464160988
    deadline_met_rate:
      mean: 0.07102735176555058
      ci95: 0.022567204262225627
    tasks_finished:
      mean: 94.875
      ci95: 2.020212289581431
    objective:
      mean: 6.75
      ci95: 2.17778464160988
  difference:
    mean: 101.0
    ci95: 4.854272221618096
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
