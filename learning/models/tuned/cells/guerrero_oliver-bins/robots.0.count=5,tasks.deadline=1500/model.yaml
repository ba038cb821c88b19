format: mrta-interference-model/1
description: tuned I(N) at 3 distances (paper 1, eq. 4)
polynomial:
  distances:
  - 138.0
  - 268.5
  - 399.0
  alpha:
  - 0.5510100277047425
  - 0.3769287772031187
  - 0.7587609325783856
  beta:
  - 5.067017105686886
  - -1.3229764502120265
  - -5.146302999067136
  gamma:
  - 14.460264427010035
  - -11.605946655599892
  - -5.879528770292707
exponential: null
source:
  tuned:
    study: guerrero_oliver-bins-deadline
    storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1500/study.db
    trial: 14
    train_seeds:
    - 2000000
    - 2000001
    - 2000002
    - 2000003
    train_value: 67.25
    objective: maximize on_time
    scenario: deadline
    overrides:
      tasks.deadline: 1500
      robots.0.count: 5
    values:
      alpha_0: 0.5510100277047425
      beta_0: 5.067017105686886
      gamma_0: 14.460264427010035
      alpha_1: 0.3769287772031187
      beta_1: -1.3229764502120265
      gamma_1: -11.605946655599892
      alpha_2: 0.7587609325783856
      beta_2: -5.146302999067136
      gamma_2: -5.879528770292707
