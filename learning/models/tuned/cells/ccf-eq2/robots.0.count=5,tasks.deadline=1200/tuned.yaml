format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=233.44702528495515,serve_late=False
params:
  slack: 233.44702528495515
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=5,tasks.deadline=1200/study.db
trial: 7
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 41.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  slack: 233.44702528495515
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
      mean: 36.25
      ci95: 5.3578068161361525
    deadline_met_rate:
      mean: 0.5677597051740887
      ci95: 0.09256330569232914
    tasks_finished:
      mean: 65.625
      ci95: 11.418759598254528
    objective:
      mean: 36.25
      ci95: 5.3578068161361525
  default:
    on_time:
      mean: 26.0
      ci95: 6.5524294513356365
    deadline_met_rate:
      mean: 0.3533800072018768
      ci95: 0.08677846950696133
    tasks_finished:
      mean: 73.5
      ci95: 1.182312125796392
    objective:
      mean: 26.0
      ci95: 6.5524294513356365
  difference:
    mean: 10.25
    ci95: 6.654492470204399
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
