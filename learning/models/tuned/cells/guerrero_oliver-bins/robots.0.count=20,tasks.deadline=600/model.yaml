format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.1310167945203289
  - 0.632017784902107
  - 0.8014292776374974
  beta:
  - 4.460068348443054
  - 1.5787716048471534
  - 2.4010298582657335
  gamma:
  - 14.470012187215538
  - 1.980220936379907
  - 12.009567525912491
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=600/study.db
    trial: 14
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 53.25
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 600
      robots.0.count: 20
    values:
      alpha_0: 1.1310167945203289
      beta_0: 4.460068348443054
      gamma_0: 14.470012187215538
      alpha_1: 0.632017784902107
      beta_1: 1.5787716048471534
      gamma_1: 1.980220936379907
      alpha_2: 0.8014292776374974
      beta_2: 2.4010298582657335
      gamma_2: 12.009567525912491
