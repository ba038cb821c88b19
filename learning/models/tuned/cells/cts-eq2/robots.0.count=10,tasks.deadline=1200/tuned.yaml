format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=163.46495489906906,serve_late=False
params:
  slack: 163.46495489906906
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=10,tasks.deadline=1200/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 119.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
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
      mean: 117.75
      ci95: 1.88270511460019
    deadline_met_rate:
      mean: 0.9989316239316239
      ci95: 0.002526307961103393
    tasks_finished:
      mean: 117.875
      ci95: 1.8117614165545484
    objective:
      mean: 117.75
      ci95: 1.88270511460019
  default:
    on_time:
      mean: 117.375
      ci95: 1.6683054322360091
    deadline_met_rate:
      mean: 0.9989406779661016
      ci95: 0.0025048985716025185
    tasks_finished:
      mean: 117.5
      ci95: 1.6720418432594222
    objective:
      mean: 117.375
      ci95: 1.6683054322360091
  difference:
    mean: 0.375
    ci95: 0.8867340943472939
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
