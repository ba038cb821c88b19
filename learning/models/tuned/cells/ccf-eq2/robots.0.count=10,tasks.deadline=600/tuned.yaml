format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=163.46495489906906,serve_late=False
params:
  slack: 163.46495489906906
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=10,tasks.deadline=600/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 23.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
values:
  slack: 163.46495489906906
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
      mean: 22.875
      ci95: 10.55069854079553
    deadline_met_rate:
      mean: 0.5647035256410257
      ci95: 0.15059100851195273
    tasks_finished:
      mean: 39.5
      ci95: 11.670119711915891
    objective:
      mean: 22.875
      ci95: 10.55069854079553
  default:
    on_time:
      mean: 7.25
      ci95: 2.2231600282811175
    deadline_met_rate:
      mean: 0.06319411183501789
      ci95: 0.019745451805716685
    tasks_finished:
      mean: 115.0
      ci95: 1.7307277347189511
    objective:
      mean: 7.25
      ci95: 2.2231600282811175
  difference:
    mean: 15.625
    ci95: 11.366173646660505
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
