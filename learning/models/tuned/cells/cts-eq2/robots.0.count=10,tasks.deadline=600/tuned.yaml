format: mrta-tuned/1
policy: cts
space: eq2
spec: cts:slack=193.73483267314276,serve_late=False
params:
  slack: 193.73483267314276
  serve_late: false
default_spec: cts
study: cts-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/cts-eq2/robots.0.count=10,tasks.deadline=600/study.db
trial: 13
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 25.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 10
values:
  slack: 193.73483267314276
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
      mean: 13.375
      ci95: 8.525042003150913
    deadline_met_rate:
      mean: 0.47645067229827504
      ci95: 0.11337112766182222
    tasks_finished:
      mean: 28.5
      ci95: 17.307277347189515
    objective:
      mean: 13.375
      ci95: 8.525042003150913
  default:
    on_time:
      mean: 7.125
      ci95: 1.8660584119021484
    deadline_met_rate:
      mean: 0.06251532292722224
      ci95: 0.01608047332885379
    tasks_finished:
      mean: 113.75
      ci95: 2.1314434965808604
    objective:
      mean: 7.125
      ci95: 1.8660584119021484
  difference:
    mean: 6.25
    ci95: 9.001448227989309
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
