format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1200/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=5,tasks.deadline=1200/model.yaml
default_spec: guerrero_oliver:interference=polynomial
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
      mean: 41.625
      ci95: 4.308028985315122
    deadline_met_rate:
      mean: 0.5594854272171976
      ci95: 0.05491393419162564
    tasks_finished:
      mean: 74.375
      ci95: 1.8391103048956186
    objective:
      mean: 41.625
      ci95: 4.308028985315122
  default:
    on_time:
      mean: 37.5
      ci95: 5.436432266203991
    deadline_met_rate:
      mean: 0.4964326408504491
      ci95: 0.06915178083148572
    tasks_finished:
      mean: 75.5
      ci95: 1.6112198358682592
    objective:
      mean: 37.5
      ci95: 5.436432266203991
  difference:
    mean: 4.125
    ci95: 4.081913198516414
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1200 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
