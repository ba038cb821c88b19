name: cbaa_scale
description: >
  The consensus-based auction (cbaa) beside paper 3's methods (bertsekas, fcfs, lexicographic)
  on the dynamic_assignment preset: n = 10, 50 and 100 robots and as many visit tasks in
  [0, 10]^2, perfect communication and comm range 2, on the 16 evaluation seeds
  (mrta_env.seed_sets: evaluation:0-15); total distance and env steps until every task is
  reached (iterations). docs/baselines.md reports it.
scenario: dynamic_assignment
points:
  - {robots.0.count: 10, tasks.count: 10}
  - {robots.0.count: 50, tasks.count: 50}
  - {robots.0.count: 100, tasks.count: 100}
grid:
  world.comm_range: [null, 2.0]
reference: cbaa
policies:
  - {name: cbaa}
  - {name: bertsekas}
  - {name: fcfs}
  - {name: lexicographic}
seeds: [5000000, 5000001, 5000002, 5000003, 5000004, 5000005, 5000006, 5000007, 5000008,
        5000009, 5000010, 5000011, 5000012, 5000013, 5000014, 5000015]
