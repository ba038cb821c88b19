format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=runs/tune/go_full/model.yaml
params:
  interference: polynomial
  model: runs/tune/go_full/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:///runs/tune/go_full.db
trial: 31
train_seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
train_value: 92.625
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
values:
  alpha_0: 0.7448474042571741
  beta_0: 9.883183756222836
  gamma_0: -3.4227473348653694
  alpha_1: 2.856132501598081
  beta_1: 2.3039375847163823
  gamma_1: -11.461906185647317
  alpha_2: 0.9157663938135905
  beta_2: -9.191704781173918
  gamma_2: 3.351080156867182
trials_finished: 40
heldout_seeds:
- 100
- 101
- 102
- 103
- 104
- 105
- 106
- 107
heldout:
  tuned:
    on_time:
      mean: 90.125
      ci95: 3.8812960246935924
    deadline_met_rate:
      mean: 0.7302813757639217
      ci95: 0.02655867798166274
    tasks_finished:
      mean: 123.375
      ci95: 1.08889232080494
    objective:
      mean: 90.125
      ci95: 3.8812960246935924
  default:
    on_time:
      mean: 53.875
      ci95: 4.34265536135298
    deadline_met_rate:
      mean: 0.4743728046981899
      ci95: 0.0345243086854078
    tasks_finished:
      mean: 113.5
      ci95: 1.2639448282738488
    objective:
      mean: 53.875
      ci95: 4.34265536135298
  difference:
    mean: 36.25
    ci95: 7.03379902719702
    paired: true
command: mrta tune guerrero_oliver --space bins --bins 3 --trials 40 --out runs/tune/go_full
  --storage sqlite:///runs/tune/go_full.db --set tasks.deadline=900 --train-seeds
  0-7 --heldout-seeds 100-107 --objective on_time --workers 1 --no-progress
date: '2026-12-14'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
