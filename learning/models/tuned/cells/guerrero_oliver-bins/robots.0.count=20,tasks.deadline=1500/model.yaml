format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 2.0367226467459547
  - 1.9642145568386693
  - 1.035308170145734
  beta:
  - 7.311188148525169
  - 1.1924923065920567
  - 3.5019162872533487
  gamma:
  - 14.391591352982253
  - 7.055594497800872
  - -12.518141523856652
exponential: null
source:
  tuned:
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
