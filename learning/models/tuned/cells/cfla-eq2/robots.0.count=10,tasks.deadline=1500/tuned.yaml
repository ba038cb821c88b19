format: mrta-tuned/1
policy: cfla
space: eq2
spec: cfla:slack=193.76823391999685,serve_late=False,improved=False
params:
  slack: 193.76823391999685
  serve_late: false
  improved: false
default_spec: cfla
study: cfla-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cfla-eq2/robots.0.count=10,tasks.deadline=1500/study.db
trial: 2
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 85.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 10
values:
  slack: 193.76823391999685
  serve_late: false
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
      mean: 83.25
      ci95: 1.595652129371118
    deadline_met_rate:
      mean: 0.9955845669753489
      ci95: 0.005097996010340155
    tasks_finished:
      mean: 83.625
      ci95: 1.7839933148580545
    objective:
      mean: 83.25
      ci95: 1.595652129371118
  default:
    on_time:
      mean: 71.625
      ci95: 2.6789034080680763
    deadline_met_rate:
      mean: 0.9256414808459028
      ci95: 0.021676960685483432
    tasks_finished:
      mean: 77.375
      ci95: 2.1402088940716544
    objective:
      mean: 71.625
      ci95: 2.6789034080680763
  difference:
    mean: 11.625
    ci95: 1.3359529125882568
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
