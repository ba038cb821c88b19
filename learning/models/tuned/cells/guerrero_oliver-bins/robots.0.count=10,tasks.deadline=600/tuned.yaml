format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=600/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=600/model.yaml
default_spec: guerrero_oliver:interference=polynomial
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
      mean: 16.5
      ci95: 2.4476186352148055
    deadline_met_rate:
      mean: 0.13878064848133406
      ci95: 0.020360467390665937
    tasks_finished:
      mean: 118.875
      ci95: 1.511293022527601
    objective:
      mean: 16.5
      ci95: 2.4476186352148055
  default:
    on_time:
      mean: 6.75
      ci95: 1.244038941268099
    deadline_met_rate:
      mean: 0.05710546577247619
      ci95: 0.010721709545532565
    tasks_finished:
      mean: 118.25
      ci95: 1.7734681886945878
    objective:
      mean: 6.75
      ci95: 1.244038941268099
  difference:
    mean: 9.75
    ci95: 2.6342714690208298
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=10 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
