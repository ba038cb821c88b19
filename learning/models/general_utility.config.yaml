command: mrta train deadline --mode utility --net set --randomize tasks.deadline=600:1500
  --randomize robots.0.count=5:20 --timesteps 1500000 --envs 1 --set env.reward.missed_penalty=40
  --set env.reward.on_time_bonus=40 --set env.reward.weight=0.25 --eval-seeds 0 --hp
  n_steps=256 --checkpoint-every 250000 --out runs/train/general_utility --no-progress
scenario: deadline
overrides:
  env.reward.missed_penalty: 40
  env.reward.on_time_bonus: 40
  env.reward.weight: 0.25
mode: utility
algo: ppo
seed: 0
envs: 1
auction: {}
hyperparams:
  n_steps: 256
  n_epochs: 5
  learning_rate: 0.0003
  reward_scale: 0.01
  batch_size: 2560
net:
  kind: set
  hidden: 64
  activation: tanh
  inputs:
  - 19
  - 16
  - 4
randomize:
  tasks.deadline:
    rule: integer
    low: 600
    high: 1500
  robots.0.count:
    rule: integer
    low: 5
    high: 20
scenario_name: deadline
scenario_config:
  name: deadline
  description: "Paper 1 \xA76: 10 robots (C=2, V=3) transport 3 objects of weight\
    \ 40 to the depot before a deadline (900 / 1200 / 1500 ticks in the paper's sweep);\
    \ objects known; 35000 ticks. The world is the one calibrated to Table 1 (docs/interference.md);\
    \ objects appear 138-200 du from the depot (inferred).\n"
  world:
    arena:
    - 600.0
    - 400.0
    ticks: 35000
    substeps: 4
    collisions: true
    depot:
      position:
      - 560.0
      - 200.0
      radius: 18.7
    known_tasks: true
    sensor_range: 60.0
    comm_range: null
    reach: 2.9
  robots:
  - count: 10
    load_capacity: 2
    speed: 3.0
    radius: 8.0
  tasks:
    kind: transport
    count: 3
    weight: 40
    deadline: 1200
    priority: 1
    spawn:
      mode: uniform
      depot_distance:
      - 138.0
      - 200.0
    respawn: true
    size: 5.5
  env:
    step_mode: event
    decision_interval: 50
    observation: dict
    strict_actions: false
    nearby_robots: 0
    reward:
      weight: 0.25
      on_time_bonus: 40.0
      late_penalty: 0.0
      missed_penalty: 40.0
      distance: 0.0
  behaviour:
    goal_gain: 1.0
    avoid_robot_gain: 5.0
    avoid_robot_range: 3.6
    avoid_static_gain: 1.4
    avoid_static_range: 10.1
    noise_gain: 0.1
    noise_period: 10
    escape_gain: 1.0
    escape_after: 40
    escape_ticks: 20
timesteps: 1500000
num_timesteps: 1500160
resumed_from: null
earlier_segments: []
total_wall_time_s: 451.885
randomize_rule: 'each episode draws every key from its own stream of the episode seed
  (mrta_env.streams: randomize, then crc32 of the key): rule integer = uniform over
  LOW..HIGH inclusive, uniform = uniform in [LOW, HIGH), choice = one of the values;
  a varying team is padded to the largest (absent robots: zero observation, reward
  0, keep only)'
padded_robots: 20
robots_range:
- 5
- 20
shape:
  mode: utility
  K: 3
  robots: 20
  observation_size: 67
  actions: 3
wall_time_s: 451.885
env_steps_per_s: 165.99
torch_threads: 1
versions:
  python: 3.11.7
  mrta-env: 0.1.0
  torch: 2.13.0+cpu
  stable-baselines3: 2.9.2
  sb3-contrib: 2.9.2
  gymnasium: 1.4.0
  pettingzoo: 1.28.0
  numpy: 2.4.6
  pymunk: 7.4.0
platform: Linux-6.18.44-fc-v3296-x86_64-with-glibc2.36
