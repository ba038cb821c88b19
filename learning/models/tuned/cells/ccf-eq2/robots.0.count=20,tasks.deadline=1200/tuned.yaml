format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=233.44702528495515,serve_late=False
params:
  slack: 233.44702528495515
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=20,tasks.deadline=1200/study.db
trial: 7
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 156.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 20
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
      mean: 141.125
      ci95: 25.773464906202513
    deadline_met_rate:
      mean: 0.9991830065359477
      ci95: 0.0019318825584908295
    tasks_finished:
      mean: 141.25
      ci95: 25.817252720814984
    objective:
      mean: 141.125
      ci95: 25.773464906202513
  default:
    on_time:
      mean: 140.5
      ci95: 25.62412405110087
    deadline_met_rate:
      mean: 0.9991776315789473
      ci95: 0.001944592312165108
    tasks_finished:
      mean: 140.625
      ci95: 25.66670786647733
    objective:
      mean: 140.5
      ci95: 25.62412405110087
  difference:
    mean: 0.625
    ci95: 1.6683054322360091
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1200 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
