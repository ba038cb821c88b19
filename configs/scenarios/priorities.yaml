name: priorities
description: >
  Paper 2 §4: 5 heterogeneous robots (configuration 3 of Table 1: load capacities 1, 1, 3, 5, 5),
  10 objects of weight 30 with priorities two each of 1..5, found by exploring; 35000 ticks.
  Other teams: configuration 1 = [3, 3, 3, 3, 3], 2 = [1, 1, 1, 1, 11], 4 = [1, 2, 3, 4, 5].
world:
  arena: [600, 400]
  ticks: 35000
  substeps: 4
  collisions: true
  depot: {position: [300, 200], radius: 20}   # paper 2, Fig. 1: the delivery point in the middle
  known_tasks: false
  sensor_range: 60
robots:
  - {count: 2, load_capacity: 1, speed: 3, radius: 5}
  - {count: 1, load_capacity: 3, speed: 3, radius: 5}
  - {count: 2, load_capacity: 5, speed: 3, radius: 5}
tasks:
  kind: transport
  count: 10
  weight: 30
  deadline: null
  priority: [1, 1, 2, 2, 3, 3, 4, 4, 5, 5]
  spawn: {mode: uniform}
  respawn: true
env:
  step_mode: event
  decision_interval: 50
