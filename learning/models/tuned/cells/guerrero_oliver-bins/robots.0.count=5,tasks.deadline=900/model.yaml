format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.3570741964284696
  - 0.5318596428385456
  - 0.29397449244364354
  beta:
  - 6.525637689317898
  - 3.4229956888646185
  - 9.01831168588066
  gamma:
  - -7.562371342392162
  - -6.37783440941772
  - -3.1897760411206537
exponential: null
source:
  tuned:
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
