format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=36.027590859852225,serve_late=False
params:
  slack: 36.027590859852225
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=5,tasks.deadline=1500/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 69.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
values:
  slack: 36.027590859852225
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
      mean: 66.875
      ci95: 2.9452050379594032
    deadline_met_rate:
      mean: 0.8809364627785681
      ci95: 0.025819228071899843
    tasks_finished:
      mean: 75.875
      ci95: 1.2186994442767698
    objective:
      mean: 66.875
      ci95: 2.9452050379594032
  default:
    on_time:
      mean: 67.75
      ci95: 4.280417788143309
    deadline_met_rate:
      mean: 0.8891211276629332
      ci95: 0.04056051982411812
    tasks_finished:
      mean: 76.125
      ci95: 1.511293022527601
    objective:
      mean: 67.75
      ci95: 4.280417788143309
  difference:
    mean: -0.875
    ci95: 1.8660584119021484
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
