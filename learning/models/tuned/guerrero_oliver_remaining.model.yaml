format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 2.969446722890573
  - 0.5058948342557865
  - 1.8950928883763993
  beta:
  - 9.775669682126894
  - -4.92349489360102
  - -9.106874986948998
  gamma:
  - 7.078895540017337
  - -9.851978880150096
  - 3.522431441269143
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:///runs/tune/go_remaining.db
    trial: 36
    train_seeds:
    - 0
    - 1
    - 2
    - 3
    - 4
    - 5
    - 6
    - 7
    train_value: 101.0
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 900
    values:
      alpha_0: 2.969446722890573
      beta_0: 9.775669682126894
      gamma_0: 7.078895540017337
      alpha_1: 0.5058948342557865
      beta_1: -4.92349489360102
      gamma_1: -9.851978880150096
      alpha_2: 1.8950928883763993
      beta_2: -9.106874986948998
      gamma_2: 3.522431441269143
