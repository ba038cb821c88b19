format: mrta-tuned/1
policy: ccf
space: eq2
spec: ccf:slack=112.78850706582898,serve_late=False
params:
  slack: 112.78850706582898
  serve_late: false
default_spec: ccf
study: ccf-eq2-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/ccf-eq2/robots.0.count=20,tasks.deadline=600/study.db
trial: 15
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 83.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 20
values:
  slack: 112.78850706582898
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
      mean: 78.0
      ci95: 7.918591652567913
    deadline_met_rate:
      mean: 0.5028603272430523
      ci95: 0.04271907147465867
    tasks_finished:
      mean: 154.875
      ci95: 2.9452050379594032
    objective:
      mean: 78.0
      ci95: 7.918591652567913
  default:
    on_time:
      mean: 75.875
      ci95: 3.1736563579610557
    deadline_met_rate:
      mean: 0.49481805833948644
      ci95: 0.02183656747878271
    tasks_finished:
      mean: 153.375
      ci95: 2.1402088940716544
    objective:
      mean: 75.875
      ci95: 3.1736563579610557
  difference:
    mean: 2.125
    ci95: 9.17380938907613
    paired: true
command: mrta tune-grid --policy cfla:eq2 --policy ccf:eq2 --policy cts:eq2 --policy
  edf:eq2 --grid tasks.deadline=600 --grid robots.0.count=20 --train-seeds tuning:0-3
  --heldout-seeds selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
