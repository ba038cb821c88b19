format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 1.6464405117819743
  - 1.6346495489906907
  - 1.3127616337880776
  beta:
  - 4.30378732744839
  - -1.5269040132219054
  - 7.835460015641594
  gamma:
  - 3.082901282149315
  - 4.376823391999682
  - 13.90988281503088
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/scratch/campaign/guerrero_oliver-bins-900-10.db
    trial: 1
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 92.75
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 900
      robots.0.count: 10
    values:
      alpha_0: 1.6464405117819743
      beta_0: 4.30378732744839
      gamma_0: 3.082901282149315
      alpha_1: 1.6346495489906907
      beta_1: -1.5269040132219054
      gamma_1: 4.376823391999682
      alpha_2: 1.3127616337880776
      beta_2: 7.835460015641594
      gamma_2: 13.90988281503088
