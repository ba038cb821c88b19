format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=246.58964704937625,serve_late=False
params:
  slack: 246.58964704937625
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=5,tasks.deadline=1200/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 41.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  slack: 246.58964704937625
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
      mean: 37.25
      ci95: 9.089753942219343
    deadline_met_rate:
      mean: 0.5968050642280094
      ci95: 0.1163080285322647
    tasks_finished:
      mean: 63.875
      ci95: 12.682329915881837
    objective:
      mean: 37.25
      ci95: 9.089753942219343
  default:
    on_time:
      mean: 24.375
      ci95: 7.008022713570088
    deadline_met_rate:
      mean: 0.3304460098928795
      ci95: 0.09372681820363496
    tasks_finished:
      mean: 73.75
      ci95: 1.5317999712271697
    objective:
      mean: 24.375
      ci95: 7.008022713570088
  difference:
    mean: 12.875
    ci95: 9.119227263125216
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=5 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
