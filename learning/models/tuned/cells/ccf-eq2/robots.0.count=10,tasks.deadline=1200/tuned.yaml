format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=164.64405117819743,serve_late=True
params:
  slack: 164.64405117819743
  serve_late: true
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=10,tasks.deadline=1200/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 121.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
values:
  slack: 164.64405117819743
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
      mean: 118.5
      ci95: 2.6437302839030155
    deadline_met_rate:
      mean: 0.9832838913382431
      ci95: 0.010160699294932553
    tasks_finished:
      mean: 120.5
      ci95: 1.7307277347189511
    objective:
      mean: 118.5
      ci95: 2.6437302839030155
  default:
    on_time:
      mean: 117.25
      ci95: 1.4651677670958134
    deadline_met_rate:
      mean: 0.9750841012192974
      ci95: 0.009830635029801797
    tasks_finished:
      mean: 120.25
      ci95: 1.244038941268099
    objective:
      mean: 117.25
      ci95: 1.4651677670958134
  difference:
    mean: 1.25
    ci95: 1.88270511460019
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
