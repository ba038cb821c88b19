format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1500/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1500/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1500/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 67.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
values:
  alpha_0: 0.5510100277047425
  beta_0: 5.067017105686886
  gamma_0: 14.460264427010035
  alpha_1: 0.3769287772031187
  beta_1: -1.3229764502120265
  gamma_1: -11.605946655599892
  alpha_2: 0.7587609325783856
  beta_2: -5.146302999067136
  gamma_2: -5.879528770292707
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
      mean: 67.625
      ci95: 2.8591950441223632
    deadline_met_rate:
      mean: 0.8894759202982887
      ci95: 0.024542738497574983
    tasks_finished:
      mean: 76.0
      ci95: 1.5480099461503192
    objective:
      mean: 67.625
      ci95: 2.8591950441223632
  default:
    on_time:
      mean: 59.625
      ci95: 0.8867340943472939
    deadline_met_rate:
      mean: 0.8156463250622292
      ci95: 0.016748926095903536
    tasks_finished:
      mean: 73.125
      ci95: 1.2980458010392135
    objective:
      mean: 59.625
      ci95: 0.8867340943472939
  difference:
    mean: 8.0
    ci95: 2.8262665558296245
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1500 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
