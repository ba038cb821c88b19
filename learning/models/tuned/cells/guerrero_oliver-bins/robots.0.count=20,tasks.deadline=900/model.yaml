format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.2224895549223977
  - 1.2139063414102789
  - 1.5326588341992153
  beta:
  - 4.438355082367235
  - 2.7537890483724334
  - -3.078883675284005
  gamma:
  - 14.50508048119691
  - -4.9786605653342555
  - 8.006478359807629
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=900/study.db
    trial: 14
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 122.25
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 900
      robots.0.count: 20
    values:
      alpha_0: 1.2224895549223977
      beta_0: 4.438355082367235
      gamma_0: 14.50508048119691
      alpha_1: 1.2139063414102789
      beta_1: 2.7537890483724334
      gamma_1: -4.9786605653342555
      alpha_2: 1.5326588341992153
      beta_2: -3.078883675284005
      gamma_2: 8.006478359807629
