name: priorities
description: >
  Paper 2 §4.3 (Fig. 2-4): 5 robots in the four teams of Table 1 (load capacities
  [3,3,3,3,3], [1,1,1,1,11], [1,1,3,5,5], [1,2,3,4,5]), 10 objects of weight 30 found by
  exploring, 35000 ticks; group threshold TH = 0 (no limit), 2, 4, 6, 8, without and with
  preemption (leader-to-leader negotiation, O = 1.5). As in §4.3 the objects carry no priority
  (every priority 1); the priority runs of §4.4 are priorities_by_priority.
scenario: priorities
set:
  tasks.priority: 1
grid:
  robots:
    - [{count: 5, load_capacity: 3}]
    - [{count: 4, load_capacity: 1}, {count: 1, load_capacity: 11}]
    - [{count: 2, load_capacity: 1}, {count: 1, load_capacity: 3}, {count: 2, load_capacity: 5}]
    - [{count: 1, load_capacity: 1}, {count: 1, load_capacity: 2}, {count: 1, load_capacity: 3},
       {count: 1, load_capacity: 4}, {count: 1, load_capacity: 5}]
policies:
  - {name: threshold_priority, threshold: 0, preemption: false}
  - {name: threshold_priority, threshold: 2, preemption: false}
  - {name: threshold_priority, threshold: 4, preemption: false}
  - {name: threshold_priority, threshold: 6, preemption: false}
  - {name: threshold_priority, threshold: 8, preemption: false}
  - {name: threshold_priority, threshold: 0, preemption: true}
  - {name: threshold_priority, threshold: 2, preemption: true}
  - {name: threshold_priority, threshold: 4, preemption: true}
  - {name: threshold_priority, threshold: 6, preemption: true}
  - {name: threshold_priority, threshold: 8, preemption: true}
# 12 runs per cell (raised from 8, where team 4's TH > 0 gain had p = 0.06; the verdicts state
# their n)
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]
