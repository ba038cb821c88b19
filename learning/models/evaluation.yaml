name: learning_general
description: >
  The general learned models (learning/models/general_task.zip, task mode, and
  general_utility.zip, the learned work capacity; the set network, trained across DL 600-1500
  and 5-20 robots) against the baselines of every cell of the
  deadline x team-size grid: the seeds' auctions and the CFSTP solvers tuned per cell
  (learning/models/tuned/cells/, the tuning campaign: tuning:0-3, checked on selection:0-7),
  the CFSTP solvers CCF and CTS at their defaults, greedy_nearest and random; the 16
  evaluation seeds (mrta_env.seed_sets: evaluation:0-15), which no training, tuning or
  checkpoint selection used. The reference of the paired differences is the per-cell tuned
  leader auction. Run from the repository root:
  mrta compare learning/models/evaluation.yaml --out runs/learning_eval
scenario: deadline
grid:
  tasks.deadline: [600, 900, 1200, 1500]
  robots.0.count: [5, 10, 20]
reference: 3
policies:
  - {name: learned, path: learning/models/general_task.zip, deterministic: false}
  - {name: learned, path: learning/models/general_task.zip}
  - {name: learned, path: learning/models/general_utility.zip}
  - {name: guerrero_oliver, per_cell: learning/models/tuned/cells/guerrero_oliver-bins}
  - {name: threshold_priority, per_cell: learning/models/tuned/cells/threshold_priority-main}
  - {name: ccf, per_cell: learning/models/tuned/cells/ccf-eq2}
  - {name: cts, per_cell: learning/models/tuned/cells/cts-eq2}
  - {name: cfla, per_cell: learning/models/tuned/cells/cfla-eq2}
  - {name: edf, per_cell: learning/models/tuned/cells/edf-eq2}
  - {name: ccf}
  - {name: cts}
  - {name: greedy_nearest}
  - {name: random}
seeds: evaluation:0-15
