format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=115.03245564773331,serve_late=True
params:
  slack: 115.03245564773331
  serve_late: true
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=10,tasks.deadline=1500/study.db
trial: 4
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 122.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 10
values:
  slack: 115.03245564773331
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
      mean: 121.125
      ci95: 2.4654012566164782
    deadline_met_rate:
      mean: 0.9989224137931034
      ci95: 0.0025480864780094543
    tasks_finished:
      mean: 121.25
      ci95: 2.2231600282811175
    objective:
      mean: 121.125
      ci95: 2.4654012566164782
  default:
    on_time:
      mean: 121.0
      ci95: 1.182312125796392
    deadline_met_rate:
      mean: 0.9979337431693989
      ci95: 0.0031987317669131916
    tasks_finished:
      mean: 121.25
      ci95: 1.0715613632272305
    objective:
      mean: 121.0
      ci95: 1.182312125796392
  difference:
    mean: 0.125
    ci95: 2.545111488394204
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
