name: priorities_by_priority
description: >
  Paper 2 §4.4 (Fig. 5-6): team 3 of Table 1 (load capacities [1,1,3,5,5]), 10 objects of
  weight 30 with priorities two each of 1..5, found by exploring, 35000 ticks; TH = 0 (no
  limit), 2, 4, 6, 8 without and with preemption. Mean time to finish an object (from first
  found) by priority: the mean_time_to_finish_p1..p5 metrics.
scenario: priorities
set:
  tasks.priority: [1, 1, 2, 2, 3, 3, 4, 4, 5, 5]
  robots:
    - {count: 2, load_capacity: 1}
    - {count: 1, load_capacity: 3}
    - {count: 2, load_capacity: 5}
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
# 16 runs per cell (raised from 8, where the priority-5 gap had p = 0.06 over 40 pairs; the
# verdicts state their n)
seeds: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
