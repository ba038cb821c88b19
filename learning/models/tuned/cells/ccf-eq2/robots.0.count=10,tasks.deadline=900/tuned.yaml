format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=10.000643851284309,serve_late=False
params:
  slack: 10.000643851284309
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=10,tasks.deadline=900/study.db
trial: 12
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 95.5
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 10
values:
  slack: 10.000643851284309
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
      mean: 94.125
      ci95: 3.5592308211075574
    deadline_met_rate:
      mean: 0.783370561689619
      ci95: 0.02416756176944118
    tasks_finished:
      mean: 120.125
      ci95: 1.1338138160057325
    objective:
      mean: 94.125
      ci95: 3.5592308211075574
  default:
    on_time:
      mean: 91.625
      ci95: 3.995382882630888
    deadline_met_rate:
      mean: 0.7586413715668889
      ci95: 0.029029728142336005
    tasks_finished:
      mean: 120.75
      ci95: 1.244038941268099
    objective:
      mean: 91.625
      ci95: 3.995382882630888
  difference:
    mean: 2.5
    ci95: 4.600828621910707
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
