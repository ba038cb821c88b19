format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=11.648524089156577,aggregation_wait=1058
params:
  threshold: 11.648524089156577
  aggregation_wait: 1058
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:////work/main/learning/models/tuned/cells/threshold_priority-main/robots.0.count=5,tasks.deadline=1500/study.db
trial: 6
train_seeds:
- 2000000
- 2000001
- 2000002
- 2000003
train_value: 63.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 1500
  robots.0.count: 5
values:
  threshold: 11.648524089156577
  aggregation_wait: 1058.0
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
      mean: 66.0
      ci95: 2.096015375547273
    deadline_met_rate:
      mean: 0.8785471493026615
      ci95: 0.021781475091386584
    tasks_finished:
      mean: 75.125
      ci95: 1.511293022527601
    objective:
      mean: 66.0
      ci95: 2.096015375547273
  default:
    on_time:
      mean: 55.5
      ci95: 1.6720418432594222
    deadline_met_rate:
      mean: 0.7829889056561592
      ci95: 0.02038498854757043
    tasks_finished:
      mean: 70.875
      ci95: 0.5357806816136153
    objective:
      mean: 55.5
      ci95: 1.6720418432594222
  difference:
    mean: 10.5
    ci95: 0.9992361235339376
    paired: true
command: mrta tune-grid --policy threshold_priority --policy guerrero_oliver:bins
  --grid tasks.deadline=1500 --grid robots.0.count=5 --train-seeds tuning:0-3 --heldout-seeds
  selection:0-7 --trials 16 --objective on_time --out learning/models/tuned/cells
  --no-progress
date: '2026-12-18'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
