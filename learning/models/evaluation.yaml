name: learning_deadline
description: >
  The shipped learned policies (learning/models/deadline_task.zip, imitation of the tuned
  auction then PPO; deadline_task_scratch.zip, PPO from scratch; deadline_bid.zip; all trained at
  DL 900) against every transport baseline, default and tuned (learning/models/tuned/, tuned at
  DL 900 on seeds 0-7), and the rollout planner on the best tuned auction; DL 900 and 1200, 16
  held-out seeds no training or tuning run used. Run from the repository root:
  mrta compare learning/models/evaluation.yaml --out runs/learning_eval
scenario: deadline
grid:
  tasks.deadline: [900, 1200]
policies:
  - {name: learned, path: learning/models/deadline_task.zip}
  - {name: learned, path: learning/models/deadline_task.zip, deterministic: false}
  - {name: learned, path: learning/models/deadline_task_scratch.zip}
  - {name: learned, path: learning/models/deadline_bid.zip}
  - {name: guerrero_oliver, interference: polynomial}
  - {name: guerrero_oliver, interference: polynomial, model: learning/models/tuned/guerrero_oliver_full.model.yaml}
  - {name: guerrero_oliver, interference: polynomial, deadline_mode: remaining}
  - {name: guerrero_oliver, interference: polynomial, deadline_mode: remaining, model: learning/models/tuned/guerrero_oliver_remaining.model.yaml}
  - {name: threshold_priority}
  - {name: threshold_priority, threshold: 5.098877131553441, aggregation_wait: 827}
  - {name: response_threshold}
  - {name: response_threshold, threshold: 25.905429724992004, steepness: 1.446705782182887}
  - {name: greedy_nearest}
  - {name: random}
  - {name: rollout_planner, deadline_mode: remaining, model: learning/models/tuned/guerrero_oliver_remaining.model.yaml}
seeds: [1000000, 1000001, 1000002, 1000003, 1000004, 1000005, 1000006, 1000007,
        1000008, 1000009, 1000010, 1000011, 1000012, 1000013, 1000014, 1000015]
