format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=1200/model.yaml
params:
  interference: polynomial
  model: learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=1200/model.yaml
default_spec: guerrero_oliver:interference=polynomial
study: guerrero_oliver-bins-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/guerrero_oliver-bins/robots.0.count=10,tasks.deadline=1200/study.db
trial: 14
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 114.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1200
  robots.0.count: 10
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
      mean: 116.875
      ci95: 1.697966518599731
    deadline_met_rate:
      mean: 0.9947101756390294
      ci95: 0.005202408706234138
    tasks_finished:
      mean: 117.5
      ci95: 1.7874879182362098
    objective:
      mean: 116.875
      ci95: 1.697966518599731
  default:
    on_time:
      mean: 70.375
      ci95: 5.054544841263272
    deadline_met_rate:
      mean: 0.8051773117646964
      ci95: 0.0503284941065512
    tasks_finished:
      mean: 87.375
      ci95: 2.4855684740484665
    objective:
      mean: 70.375
      ci95: 5.054544841263272
  difference:
    mean: 46.5
    ci95: 4.956050002991114
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1200 --grid robots.0.count=10 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
