format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=900/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=900/model.yaml
default_spec: guerrero_oliver:interference=polynomial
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
      mean: 125.375
      ci95: 4.308028985315122
    deadline_met_rate:
      mean: 0.9540474683167818
      ci95: 0.019375905488466537
    tasks_finished:
      mean: 131.375
      ci95: 2.2315652001439403
    objective:
      mean: 125.375
      ci95: 4.308028985315122
  default:
    on_time:
      mean: 49.5
      ci95: 4.378433321068451
    deadline_met_rate:
      mean: 0.4761908630681824
      ci95: 0.04340736500718572
    tasks_finished:
      mean: 104.0
      ci95: 2.364624251592784
    objective:
      mean: 49.5
      ci95: 4.378433321068451
  difference:
    mean: 75.875
    ci95: 3.9324099434738917
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=900 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
