format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=183.89449229297946,serve_late=False
params:
  slack: 183.89449229297946
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=20,tasks.deadline=1500/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 131.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  slack: 183.89449229297946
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
      mean: 129.5
      ci95: 1.6112198358682592
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 129.5
      ci95: 1.6112198358682592
    objective:
      mean: 129.5
      ci95: 1.6112198358682592
  default:
    on_time:
      mean: 127.125
      ci95: 1.2186994442767698
    deadline_met_rate:
      mean: 0.9990079365079365
      ci95: 0.0023458573924531505
    tasks_finished:
      mean: 127.25
      ci95: 1.0715613632272305
    objective:
      mean: 127.125
      ci95: 1.2186994442767698
  difference:
    mean: 2.375
    ci95: 1.2589978628012124
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=1500 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
