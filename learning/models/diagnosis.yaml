name: learning_diagnosis
description: >
  What the shipped task-mode model decides, beside the tuned auction and greedy_nearest: serve
  shares per task slot, coalitions, objects finished, on time, missed, trapped ticks (the
  Diagnosis section of summary.md), at DL 900 on the first four selection seeds. Run from the
  repository root:
  mrta compare learning/models/diagnosis.yaml --out runs/learning_diagnosis
scenario: deadline
set:
  tasks.deadline: 900
policies:
  - {name: learned, path: learning/models/general_task.zip, deterministic: false}
  - {name: guerrero_oliver, interference: polynomial, model: learning/models/tuned/guerrero_oliver_full.model.yaml}
  - {name: greedy_nearest}
seeds: [4000000, 4000001, 4000002, 4000003]
