name: deadline_auction
description: >
  Paper 1 §6 (Fig. 5-6): 10 robots (C=2, V=3), 3 objects of weight 40, deadline 900 / 1200 /
  1500 ticks, 35000 ticks, 4 repetitions; the leader auction without and with the polynomial
  interference term (eq. 3-6; alpha, beta, gamma from the model fitted on this world,
  configs/models/interference_default.yaml). The paper reports 63.4% -> 88.7% of the tasks
  meeting the deadline at 1200 and 24% -> 42.6% at 900.
scenario: deadline
grid:
  tasks.deadline: [900, 1200, 1500]
policies:
  # the paper's reading of eq. 1: DL is the task's deadline
  - {name: guerrero_oliver, interference: none, deadline_mode: full}
  - {name: guerrero_oliver, interference: polynomial, deadline_mode: full}
  # this project's reading: DL is the time left before the deadline
  - {name: guerrero_oliver, interference: none, deadline_mode: remaining}
  - {name: guerrero_oliver, interference: polynomial, deadline_mode: remaining}
# 16 repetitions (the paper ran 4) on seeds no test uses, so that a 10-point gain is resolved
seeds: [100, 101, 102, 103, 104, 105, 106, 107, 108, 109, 110, 111, 112, 113, 114, 115]
