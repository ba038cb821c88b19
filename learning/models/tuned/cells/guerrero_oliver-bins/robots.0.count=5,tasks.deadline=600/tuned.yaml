format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=600/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=600/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=600/study.db
trial: 9
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 0.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 600
  robots.0.count: 5
values:
  alpha_0: 2.9302832645710115
  beta_0: 2.0969103949009202
  gamma_0: 7.177907381949051
  alpha_1: 0.11756337676296202
  beta_1: -4.343860748471808
  gamma_1: -11.394103163604932
  alpha_2: 0.8884205925664348
  beta_2: -7.625445620915119
  gamma_2: -5.460504618180719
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
      mean: 0.125
      ci95: 0.295578031449098
    deadline_met_rate:
      mean: 0.001736111111111111
      ci95: 0.004105250436793027
    tasks_finished:
      mean: 71.125
      ci95: 1.2186994442767698
    objective:
      mean: 0.125
      ci95: 0.295578031449098
  default:
    on_time:
      mean: 0.125
      ci95: 0.295578031449098
    deadline_met_rate:
      mean: 0.0017857142857142857
      ci95: 0.004222543306415685
    tasks_finished:
      mean: 72.5
      ci95: 1.182312125796392
    objective:
      mean: 0.125
      ci95: 0.295578031449098
  difference:
    mean: 0.0
    ci95: 0.44687197955905245
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
