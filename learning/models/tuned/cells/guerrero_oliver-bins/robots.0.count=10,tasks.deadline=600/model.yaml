format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.729376359573025
  - 0.8730953491696638
  - 1.2128333742267101
  beta:
  - 2.3072474101519855
  - -4.204605667211535
  - 3.247772449672852
  gamma:
  - 12.716056492376246
  - 6.388962947976825
  - 13.78054524412158
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=600/study.db
    trial: 10
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 15.75
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 600
      robots.0.count: 10
    values:
      alpha_0: 1.729376359573025
      beta_0: 2.3072474101519855
      gamma_0: 12.716056492376246
      alpha_1: 0.8730953491696638
      beta_1: -4.204605667211535
      gamma_1: 6.388962947976825
      alpha_2: 1.2128333742267101
      beta_2: 3.247772449672852
      gamma_2: 13.78054524412158
