name: cfstp_deadline
description: >
  The CFSTP solvers (EDF, CFLA, CFLA+, CCF, CTS) with default parameters and tuned per cell,
  beside the seeds' auctions tuned per cell (guerrero_oliver, threshold_priority) and
  greedy_nearest, on the deadline preset (10 robots) at DL 600 / 900 / 1200 / 1500, on the 16
  evaluation seeds (mrta_env.seed_sets: evaluation:0-15), nothing chosen on them. The per-cell
  parameters are the tuning campaign's (learning/models/tuned/cells/: tuned on tuning:0-3,
  checked on selection:0-7, objective on_time). The reference of the paired differences is the
  per-cell tuned leader auction. docs/baselines.md reports it.
scenario: deadline
grid:
  tasks.deadline: [600, 900, 1200, 1500]
reference: 0
policies:
  - {name: guerrero_oliver, per_cell: learning/models/tuned/cells/guerrero_oliver-bins}
  - {name: threshold_priority, per_cell: learning/models/tuned/cells/threshold_priority-main}
  - {name: greedy_nearest}
  - {name: edf}
  - {name: edf, per_cell: learning/models/tuned/cells/edf-eq2}
  - {name: cfla}
  - {name: cfla, improved: true}
  - {name: cfla, per_cell: learning/models/tuned/cells/cfla-eq2}
  - {name: ccf}
  - {name: ccf, per_cell: learning/models/tuned/cells/ccf-eq2}
  - {name: cts}
  - {name: cts, per_cell: learning/models/tuned/cells/cts-eq2}
seeds: [5000000, 5000001, 5000002, 5000003, 5000004, 5000005, 5000006, 5000007, 5000008,
        5000009, 5000010, 5000011, 5000012, 5000013, 5000014, 5000015]
