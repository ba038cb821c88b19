name: cfstp_deadline
description: >
  The CFSTP solvers (EDF, CFLA, CFLA+, CCF, CTS; default parameters) beside the seeds'
  auctions as shipped in learning/models/tuned/ (tuned at DL 900 on seeds 0-7) and
  greedy_nearest, on the deadline preset (10 robots) at DL 600 / 900 / 1200 / 1500, on the 16
  evaluation seeds (mrta_env.seed_sets: evaluation:0-15), nothing chosen on them. The reference
  of the paired differences is the tuned leader auction. docs/baselines.md reports it.
scenario: deadline
grid:
  tasks.deadline: [600, 900, 1200, 1500]
reference: 0
policies:
  - {name: guerrero_oliver, interference: polynomial, model: learning/models/tuned/guerrero_oliver_full.model.yaml}
  - {name: threshold_priority, threshold: 5.098877131553441, aggregation_wait: 827}
  - {name: greedy_nearest}
  - {name: edf}
  - {name: cfla}
  - {name: cfla, improved: true}
  - {name: ccf}
  - {name: cts}
seeds: [5000000, 5000001, 5000002, 5000003, 5000004, 5000005, 5000006, 5000007, 5000008,
        5000009, 5000010, 5000011, 5000012, 5000013, 5000014, 5000015]
