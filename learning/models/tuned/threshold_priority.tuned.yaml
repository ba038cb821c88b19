format: mrta-tuned/1
policy: threshold_priority
space: main
spec: threshold_priority:threshold=5.098877131553441,aggregation_wait=827
params:
  threshold: 5.098877131553441
  aggregation_wait: 827
default_spec: threshold_priority
study: threshold_priority-main-deadline
storage: sqlite:///runs/tune/tp.db
trial: 23
train_seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
train_value: 89.25
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
values:
  threshold: 5.098877131553441
  aggregation_wait: 827.0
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
      mean: 86.25
      ci95: 3.3366108644720183
    deadline_met_rate:
      mean: 0.6961680903675396
      ci95: 0.024274353078390175
    tasks_finished:
      mean: 123.875
      ci95: 0.941352557300095
    objective:
      mean: 86.25
      ci95: 3.3366108644720183
  default:
    on_time:
      mean: 66.25
      ci95: 5.031032324988538
    deadline_met_rate:
      mean: 0.55573189475739
      ci95: 0.03710679645057917
    tasks_finished:
      mean: 119.125
      ci95: 1.2186994442767698
    objective:
      mean: 66.25
      ci95: 5.031032324988538
  difference:
    mean: 20.0
    ci95: 3.76541022920038
    paired: true
command: mrta tune threshold_priority --trials 25 --out runs/tune/tp --storage sqlite:///runs/tune/tp.db
  --set tasks.deadline=900 --train-seeds 0-7 --heldout-seeds 100-107 --objective on_time
  --workers 1 --no-progress
date: '2026-12-14'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
