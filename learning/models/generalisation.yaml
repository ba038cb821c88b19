name: learning_generalisation
description: >
  The shipped learned policies, trained with 10 robots at DL 900, at 5, 10 and 20 robots and DL
  900, 1200 and 1500 (any_team_size: the network is shared over robots), beside the tuned
  auction, the tuned threshold auction, greedy_nearest and random; 6 held-out seeds. Run from
  the repository root:
  mrta compare learning/models/generalisation.yaml --out runs/learning_generalisation
scenario: deadline
grid:
  robots.0.count: [5, 10, 20]
  tasks.deadline: [900, 1200, 1500]
policies:
  - {name: learned, path: learning/models/deadline_task.zip, any_team_size: true}
  - {name: learned, path: learning/models/deadline_task.zip, any_team_size: true, deterministic: false}
  - {name: learned, path: learning/models/deadline_task_scratch.zip, any_team_size: true}
  - {name: learned, path: learning/models/deadline_bid.zip, any_team_size: true}
  - {name: guerrero_oliver, interference: polynomial, deadline_mode: remaining, model: learning/models/tuned/guerrero_oliver_remaining.model.yaml}
  - {name: threshold_priority, threshold: 5.098877131553441, aggregation_wait: 827}
  - {name: greedy_nearest}
  - {name: random}
seeds: [1000200, 1000201, 1000202, 1000203, 1000204, 1000205]
