format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 0.7448474042571741
  - 2.856132501598081
  - 0.9157663938135905
  beta:
  - 9.883183756222836
  - 2.3039375847163823
  - -9.191704781173918
  gamma:
  - -3.4227473348653694
  - -11.461906185647317
  - 3.351080156867182
exponential: null
source:
  tuned:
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
