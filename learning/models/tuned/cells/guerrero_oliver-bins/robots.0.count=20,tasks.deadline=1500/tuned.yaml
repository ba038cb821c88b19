format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1500/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1500/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1500/study.db
trial: 15
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 122.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 20
values:
  alpha_0: 2.0367226467459547
  beta_0: 7.311188148525169
  gamma_0: 14.391591352982253
  alpha_1: 1.9642145568386693
  beta_1: 1.1924923065920567
  gamma_1: 7.055594497800872
  alpha_2: 1.035308170145734
  beta_2: 3.5019162872533487
  gamma_2: -12.518141523856652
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
      mean: 120.875
      ci95: 2.7342394406729076
    deadline_met_rate:
      mean: 1.0
      ci95: 0.0
    tasks_finished:
      mean: 120.875
      ci95: 2.7342394406729076
    objective:
      mean: 120.875
      ci95: 2.7342394406729076
  default:
    on_time:
      mean: 78.0
      ci95: 3.1598620706846225
    deadline_met_rate:
      mean: 0.9732431919763689
      ci95: 0.01556446021787588
    tasks_finished:
      mean: 80.125
      ci95: 2.505573371953241
    objective:
      mean: 78.0
      ci95: 3.1598620706846225
  difference:
    mean: 42.875
    ci95: 2.020212289581431
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1500 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
