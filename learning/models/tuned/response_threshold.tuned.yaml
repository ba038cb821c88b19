format: mrta-tuned/1
policy: response_threshold
space: main
spec: response_threshold:threshold=25.905429724992004,steepness=1.446705782182887
params:
  threshold: 25.905429724992004
  steepness: 1.446705782182887
default_spec: response_threshold
study: response_threshold-main-deadline
storage: sqlite:///runs/tune/rt.db
trial: 24
train_seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
train_value: 40.75
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
values:
  threshold: 25.905429724992004
  steepness: 1.446705782182887
trials_finished: 25
heldout_seeds:
- 100
- 101
- 102
- 103
- 104
- 105
- 106
- 107
heldout:
  tuned:
    on_time:
      mean: 39.25
      ci95: 6.252216512327159
    deadline_met_rate:
      mean: 0.3837626467095647
      ci95: 0.04727257613787249
    tasks_finished:
      mean: 101.75
      ci95: 4.162151319988081
    objective:
      mean: 39.25
      ci95: 6.252216512327159
  default:
    on_time:
      mean: 13.875
      ci95: 3.6968360618909113
    deadline_met_rate:
      mean: 0.15419644048975337
      ci95: 0.039832121965230165
    tasks_finished:
      mean: 89.75
      ci95: 2.17778464160988
    objective:
      mean: 13.875
      ci95: 3.6968360618909113
  difference:
    mean: 25.375
    ci95: 7.050635861555986
    paired: true
command: mrta tune response_threshold --trials 25 --out runs/tune/rt --storage sqlite:///runs/tune/rt.db
  --set tasks.deadline=900 --train-seeds 0-7 --heldout-seeds 100-107 --objective on_time
  --workers 1 --no-progress
date: '2026-12-14'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
