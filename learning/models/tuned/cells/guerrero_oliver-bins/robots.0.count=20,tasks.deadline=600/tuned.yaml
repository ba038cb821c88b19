format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=600/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=20,tasks.deadline=600/model.yaml
default_spec: guerrero_oliver:interference=polynomial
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
      mean: 53.125
      ci95: 5.162048398259532
    deadline_met_rate:
      mean: 0.3665243671717592
      ci95: 0.03408129843962643
    tasks_finished:
      mean: 144.875
      ci95: 2.622399973418665
    objective:
      mean: 53.125
      ci95: 5.162048398259532
  default:
    on_time:
      mean: 6.625
      ci95: 1.9446634273835943
    deadline_met_rate:
      mean: 0.048950639478703185
      ci95: 0.014156889179192994
    tasks_finished:
      mean: 135.125
      ci95: 1.443714664961739
    objective:
      mean: 6.625
      ci95: 1.9446634273835943
  difference:
    mean: 46.5
    ci95: 5.016125529778267
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=600 --grid robots.0.count=20 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
