name: interference
description: >
  Paper 1 §5.1: N homogeneous robots (C=2, V=3) serve one object that always reappears at the
  same distance from the depot (D1..D7 = 138, 184, 247, 282, 329, 359, 399); 40000 ticks.
  Sweep robots.0.count over 1..8 and tasks.spawn.distance over D1..D7.
world:
  arena: [600, 400]
  ticks: 40000
  substeps: 4
  collisions: true
  depot: {position: [560, 200], radius: 18.7}
  reach: 2.9
  known_tasks: true
robots:
  - {count: 8, load_capacity: 2, speed: 3, radius: 8.0}
tasks:
  kind: transport
  count: 1
  # §5.1 gives no weight: the paper puts the whole gap to eq. 2 down to interference ("can
  # only be due to the interference"), so the object is never used up in 40000 ticks (no
  # robot waits for a respawn)
  weight: 100000
  deadline: null
  priority: 1
  spawn: {mode: ring, distance: 138}
  respawn: true
  size: 5.5
env:
  step_mode: event
  decision_interval: 50
# calibrated to paper 1's Table 1 (`mrta calibrate-world`, docs/interference.md): the paper
# fixes C = 2 and V = 3 but not the robots' size, their avoidance, the depot's and objects'
# size nor how close a robot must come to load or unload
behaviour:
  avoid_robot_gain: 5.0
  avoid_robot_range: 3.6
  avoid_static_gain: 1.4
  avoid_static_range: 10.1
