command: mrta train deadline --mode task --algo maskable_ppo --timesteps 8000000 --seed
  0 --out runs/train/deadline_task_bc_lr0.0003 --hp n_steps=256 --hp learning_rate=0.0003
  --checkpoint-every 250000 --keep-checkpoints 0 --set tasks.deadline=900 --set env.reward.weight=0.25
  --set env.reward.on_time_bonus=40 --imitate guerrero_oliver:interference=polynomial,deadline_mode=remaining,model=learning/models/tuned/guerrero_oliver_remaining.model.yaml
  --imitate-episodes 16 --eval-seeds 0 --no-progress --resume
scenario: deadline
overrides:
  tasks.deadline: 900
  env.reward.weight: 0.25
  env.reward.on_time_bonus: 40
mode: task
algo: maskable_ppo
seed: 0
envs: 1
auction: {}
hyperparams:
  n_steps: 256
  n_epochs: 5
  learning_rate: 0.0003
  batch_size: 1280
imitate:
  teacher: guerrero_oliver:interference=polynomial,deadline_mode=remaining,model=learning/models/tuned/guerrero_oliver_remaining.model.yaml
  episodes: 16
  epochs: 30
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
    deadline: 900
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
      distance: 0.0
  behaviour:
    goal_gain: 1.0
    avoid_robot_gain: 5.0
    avoid_robot_range: 3.6
    avoid_static_gain: 1.4
    avoid_static_range: 10.1
    noise_gain: 0.1
    noise_period: 10
timesteps: 8000000
num_timesteps: 8000000
resumed_from: runs/train/deadline_task_bc_lr0.0003/checkpoints/step_000004001280.zip
earlier_segments:
- command: mrta train deadline --mode task --algo maskable_ppo --timesteps 4000000
    --seed 0 --out runs/train/deadline_task_bc_lr0.0003 --hp n_steps=256 --hp learning_rate=0.0003
    --checkpoint-every 250000 --keep-checkpoints 0 --set tasks.deadline=900 --set
    env.reward.weight=0.25 --set env.reward.on_time_bonus=40 --imitate guerrero_oliver:interference=polynomial,deadline_mode=remaining,model=learning/models/tuned/guerrero_oliver_remaining.model.yaml
    --imitate-episodes 16 --eval-seeds 0 --no-progress
  num_timesteps: 4001280
  resumed_from: null
  wall_time_s: 1215.021
  env_steps_per_s: 329.32
  imitation:
    teacher: guerrero_oliver:interference=polynomial,deadline_mode=remaining,model=learning/models/tuned/guerrero_oliver_remaining.model.yaml
    episodes: 16
    epochs: 30
    decisions: 21410
    teacher_on_time: 99.5
    cross_entropy: 0.2462
    value_mse: 9887.8779
    agreement: 0.9032
    wall_time_s: 41.8
total_wall_time_s: 2084.681
shape:
  mode: task
  K: 3
  robots: 10
  observation_size: 53
  actions: 5
wall_time_s: 869.66
env_steps_per_s: 459.8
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
platform: Linux-6.18.44-fc-v1478-x86_64-with-glibc2.36
