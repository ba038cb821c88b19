format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=900/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=900/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/scratch/campaign/guerrero_oliver-bins-900-10.db
trial: 1
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 92.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
  robots.0.count: 10
values:
  alpha_0: 1.6464405117819743
  beta_0: 4.30378732744839
  gamma_0: 3.082901282149315
  alpha_1: 1.6346495489906907
  beta_1: -1.5269040132219054
  gamma_1: 4.376823391999682
  alpha_2: 1.3127616337880776
  beta_2: 7.835460015641594
  gamma_2: 13.90988281503088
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
      mean: 90.25
      ci95: 1.985942516985768
    deadline_met_rate:
      mean: 0.7833965834574504
      ci95: 0.022910856408171983
    tasks_finished:
      mean: 115.25
      ci95: 1.935012432687899
    objective:
      mean: 90.25
      ci95: 1.985942516985768
  default:
    on_time:
      mean: 55.25
      ci95: 6.123124593546677
    deadline_met_rate:
      mean: 0.5272560980173082
      ci95: 0.05679788611149661
    tasks_finished:
      mean: 104.75
      ci95: 1.3953573089433062
    objective:
      mean: 55.25
      ci95: 6.123124593546677
  difference:
    mean: 35.0
    ci95: 6.429368179363383
    paired: true
command: mrta tune guerrero_oliver --space bins --set tasks.deadline=900 --set robots.0.count=10
  --train-seeds 2000000-2000003 --heldout-seeds 4000000-4000007 --trials 16 --objective
  on_time --out learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=900
  --storage sqlite:////work/scratch/campaign/guerrero_oliver-bins-900-10.db --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
