format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=900/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=900/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=900/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 8.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 5
values:
  alpha_0: 1.3570741964284696
  beta_0: 6.525637689317898
  gamma_0: -7.562371342392162
  alpha_1: 0.5318596428385456
  beta_1: 3.4229956888646185
  gamma_1: -6.37783440941772
  alpha_2: 0.29397449244364354
  beta_2: 9.01831168588066
  gamma_2: -3.1897760411206537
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
      mean: 9.0
      ci95: 3.4614554694379023
    deadline_met_rate:
      mean: 0.12111470040813949
      ci95: 0.044437535677120436
    tasks_finished:
      mean: 73.875
      ci95: 1.9188195753498543
    objective:
      mean: 9.0
      ci95: 3.4614554694379023
  default:
    on_time:
      mean: 8.5
      ci95: 2.4064792576159384
    deadline_met_rate:
      mean: 0.11441083748942438
      ci95: 0.03253051725179759
    tasks_finished:
      mean: 74.375
      ci95: 1.4087103147091928
    objective:
      mean: 8.5
      ci95: 2.4064792576159384
  difference:
    mean: 0.5
    ci95: 2.605689015963127
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=900 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
