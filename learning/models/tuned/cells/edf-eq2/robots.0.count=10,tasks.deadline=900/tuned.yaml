format: mrta-tuned/1
policy: edf
space: eq2
spec: edf:slack=164.64405117819743,serve_late=True
params:
  slack: 164.64405117819743
  serve_late: true
default_spec: edf
study: edf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/edf-eq2/robots.0.count=10,tasks.deadline=900/study.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 89.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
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
      mean: 86.75
      ci95: 5.522983340013823
    deadline_met_rate:
      mean: 0.7855873159481532
      ci95: 0.0413429042418572
    tasks_finished:
      mean: 110.375
      ci95: 2.8240576719002854
    objective:
      mean: 86.75
      ci95: 5.522983340013823
  default:
    on_time:
      mean: 15.25
      ci95: 2.6719058251765135
    deadline_met_rate:
      mean: 0.1561133673905164
      ci95: 0.027486529503622053
    tasks_finished:
      mean: 97.75
      ci95: 1.7162444028158215
    objective:
      mean: 15.25
      ci95: 2.6719058251765135
  difference:
    mean: 71.5
    ci95: 6.582835319750957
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
