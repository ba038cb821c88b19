format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.6684185810140735
  - 2.1813234990713353
  - 0.19331829591528638
  beta:
  - 5.570289747603698
  - 5.6900029119626705
  - 0.6584820527736279
  gamma:
  - 14.118527223777297
  - 10.482576244545438
  - -12.103210865628228
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1200/study.db
    trial: 14
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 125.25
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 1200
      robots.0.count: 20
    values:
      alpha_0: 1.6684185810140735
      beta_0: 5.570289747603698
      gamma_0: 14.118527223777297
      alpha_1: 2.1813234990713353
      beta_1: 5.6900029119626705
      gamma_1: 10.482576244545438
      alpha_2: 0.19331829591528638
      beta_2: 0.6584820527736279
      gamma_2: -12.103210865628228
