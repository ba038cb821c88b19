format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1200/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=1200/model.yaml
default_spec: guerrero_oliver:interference=polynomial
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
trials_finished: 16
heldout_seeds:
- 4000000
- 4000001
- 4000002
- 4000003
- 4000004
- 4000005
- 4000006
- 4000007
heldout:
  tuned:
    on_time:
      mean: 124.125
      ci95: 1.755786110094483
    deadline_met_rate:
      mean: 0.9969837398373984
      ci95: 0.004989337348980877
    tasks_finished:
      mean: 124.5
      ci95: 1.6112198358682592
    objective:
      mean: 124.125
      ci95: 1.755786110094483
  default:
    on_time:
      mean: 67.75
      ci95: 4.551737166668784
    deadline_met_rate:
      mean: 0.7876077945720261
      ci95: 0.047008039189575475
    tasks_finished:
      mean: 86.0
      ci95: 2.278608943849444
    objective:
      mean: 67.75
      ci95: 4.551737166668784
  difference:
    mean: 56.375
    ci95: 3.8164410667550888
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1200 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
