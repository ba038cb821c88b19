format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 2.9302832645710115
  - 0.11756337676296202
  - 0.8884205925664348
  beta:
  - 2.0969103949009202
  - -4.343860748471808
  - -7.625445620915119
  gamma:
  - 7.177907381949051
  - -11.394103163604932
  - -5.460504618180719
exponential: null
source:
  tuned:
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
