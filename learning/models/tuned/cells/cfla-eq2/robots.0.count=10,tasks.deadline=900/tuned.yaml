format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=180.24194695057403,serve_late=True,improved=True
params:
  slack: 180.24194695057403
  serve_late: true
  improved: true
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=10,tasks.deadline=900/study.db
trial: 10
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 92.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 10
values:
  slack: 180.24194695057403
  serve_late: true
  improved: true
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
      mean: 92.5
      ci95: 4.0956493445682325
    deadline_met_rate:
      mean: 0.8194430417164891
      ci95: 0.030524203013449932
    tasks_finished:
      mean: 112.875
      ci95: 2.5840447082957345
    objective:
      mean: 92.5
      ci95: 4.0956493445682325
  default:
    on_time:
      mean: 16.0
      ci95: 3.1598620706846225
    deadline_met_rate:
      mean: 0.1614401886617233
      ci95: 0.03269816744013121
    tasks_finished:
      mean: 99.25
      ci95: 1.3218651419515077
    objective:
      mean: 16.0
      ci95: 3.1598620706846225
  difference:
    mean: 76.5
    ci95: 5.774858659846956
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=900 --grid robots.0.count=10 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
