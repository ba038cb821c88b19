format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=230.44567561787656,serve_late=True,improved=False
params:
  slack: 230.44567561787656
  serve_late: true
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=5,tasks.deadline=1200/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 35.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 5
values:
  slack: 230.44567561787656
  serve_late: true
  improved: false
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
      mean: 35.375
      ci95: 3.4596521583129394
    deadline_met_rate:
      mean: 0.5103177463644332
      ci95: 0.045389954828591955
    tasks_finished:
      mean: 69.25
      ci95: 1.244038941268099
    objective:
      mean: 35.375
      ci95: 3.4596521583129394
  default:
    on_time:
      mean: 19.375
      ci95: 4.284789279789639
    deadline_met_rate:
      mean: 0.2751891785495582
      ci95: 0.05994691819296404
    tasks_finished:
      mean: 70.375
      ci95: 0.6220194706340495
    objective:
      mean: 19.375
      ci95: 4.284789279789639
  difference:
    mean: 16.0
    ci95: 4.239399833744437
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
