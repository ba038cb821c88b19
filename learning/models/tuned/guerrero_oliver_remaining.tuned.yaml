format: mrta-tuned/1
policy: guerrero_oliver
space: bins
spec: guerrero_oliver:interference=polynomial,model=runs/tune/go_remaining/model.yaml,deadline_mode=remaining
params:
  interference: polynomial
  model: runs/tune/go_remaining/model.yaml
  deadline_mode: remaining
default_spec: guerrero_oliver:interference=polynomial,deadline_mode=remaining
study: guerrero_oliver-bins-deadline
storage: sqlite:///runs/tune/go_remaining.db
trial: 36
train_seeds:
- 0
- 1
- 2
- 3
- 4
- 5
- 6
- 7
train_value: 101.0
objective: maximize on_time
scenario: deadline
overrides:
  tasks.deadline: 900
values:
  alpha_0: 2.969446722890573
  beta_0: 9.775669682126894
  gamma_0: 7.078895540017337
  alpha_1: 0.5058948342557865
  beta_1: -4.92349489360102
  gamma_1: -9.851978880150096
  alpha_2: 1.8950928883763993
  beta_2: -9.106874986948998
  gamma_2: 3.522431441269143
trials_finished: 40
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
      mean: 96.875
      ci95: 3.3571210992629963
    deadline_met_rate:
      mean: 0.781186598478888
      ci95: 0.025159422584197528
    tasks_finished:
      mean: 124.0
      ci95: 0.6319724141369244
    objective:
      mean: 96.875
      ci95: 3.3571210992629963
  default:
    on_time:
      mean: 81.125
      ci95: 5.142669452712159
    deadline_met_rate:
      mean: 0.6771679983468797
      ci95: 0.03837473838311868
    tasks_finished:
      mean: 119.75
      ci95: 0.8653638673594756
    objective:
      mean: 81.125
      ci95: 5.142669452712159
  difference:
    mean: 15.75
    ci95: 7.174348361778093
    paired: true
command: mrta tune guerrero_oliver --space bins --bins 3 --trials 40 --param deadline_mode=remaining
  --out runs/tune/go_remaining --storage sqlite:///runs/tune/go_remaining.db --set
  tasks.deadline=900 --train-seeds 0-7 --heldout-seeds 100-107 --objective on_time
  --workers 1 --no-progress
date: '2026-12-14'
versions:
  mrta-env: 0.1.0
  optuna: 5.1.0
  pymunk: 7.4.0
  numpy: 2.4.6
