format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 0.6266302682845041
  - 0.7598748076193463
  - 0.47690875093655916
  beta:
  - -6.773809642300074
  - -0.6737845428738751
  - -7.792497176713898
  gamma:
  - 4.593249763961953
  - -7.667232239951918
  - 4.689887683958204
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1200/study.db
    trial: 7
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 40.75
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 1200
      robots.0.count: 5
    values:
      alpha_0: 0.6266302682845041
      beta_0: -6.773809642300074
      gamma_0: 4.593249763961953
      alpha_1: 0.7598748076193463
      beta_1: -0.6737845428738751
      gamma_1: -7.667232239951918
      alpha_2: 0.47690875093655916
      beta_2: -7.792497176713898
      gamma_2: 4.689887683958204
