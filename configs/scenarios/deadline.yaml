name: deadline
description: >
  Paper 1 §6: 10 robots (C=2, V=3) transport 3 objects of weight 40 to the depot before a
  deadline (900 / 1200 / 1500 ticks in the paper's sweep); objects known; 35000 ticks. The
  world is the one calibrated to Table 1 (docs/interference.md); objects appear 138-200 du
  from the depot (inferred).
world:
  arena: [600, 400]
  ticks: 35000
  substeps: 4
  collisions: true
  depot: {position: [560, 200], radius: 18.7}
  reach: 2.9
  known_tasks: true
  sensor_range: 60
  comm_range: null
robots:
  - {count: 10, load_capacity: 2, speed: 3, radius: 8.0}
tasks:
  kind: transport
  count: 3
  weight: 40
  deadline: 1200
  priority: 1
  # inferred, not stated by the paper: objects inside §5.1's range of distances, in the band
  # [138, 200] du where the auction without interference meets the paper's 63.4% at DL 1200
  # (the paper's 557 objects in 4 runs are out of reach: docs/reproduction.md says why)
  spawn: {mode: uniform, depot_distance: [138, 200]}
  respawn: true
  size: 5.5
env:
  step_mode: event
  decision_interval: 50
  observation: dict
  strict_actions: false
  reward: {weight: 1.0, on_time_bonus: 10.0, late_penalty: 0.0, distance: 0.0}
# calibrated to paper 1's Table 1 (`mrta calibrate-world`, docs/interference.md): the paper
# fixes C = 2 and V = 3 but not the robots' size, their avoidance, the depot's and objects'
# size nor how close a robot must come to load or unload
behaviour:
  avoid_robot_gain: 5.0
  avoid_robot_range: 3.6
  avoid_static_gain: 1.4
  avoid_static_range: 10.1
