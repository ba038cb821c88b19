format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=26.13878991046221,serve_late=False
params:
  slack: 26.13878991046221
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=5,tasks.deadline=1500/study.db
trial: 6
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 63.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
values:
  slack: 26.13878991046221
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
      mean: 61.75
      ci95: 3.087946814955287
    deadline_met_rate:
      mean: 0.813405287269743
      ci95: 0.02789910652876005
    tasks_finished:
      mean: 75.875
      ci95: 1.6381073628339091
    objective:
      mean: 61.75
      ci95: 3.087946814955287
  default:
    on_time:
      mean: 60.25
      ci95: 2.9218046993968243
    deadline_met_rate:
      mean: 0.7963434210018565
      ci95: 0.028644229795254193
    tasks_finished:
      mean: 75.625
      ci95: 1.4087103147091928
    objective:
      mean: 60.25
      ci95: 2.9218046993968243
  difference:
    mean: 1.5
    ci95: 2.3220149192254786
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
