name: paired
description: >
  Common random numbers at work: the tuned leader auction against greedy_nearest on the
  deadline preset at DL 900, 16 seeds no test or tuning uses. summary.md gives the paired
  difference seed by seed beside the unpaired one; docs/world.md reports the variance
  reduction measured against the world before common random numbers (preset version 0).
scenario: deadline
grid:
  tasks.deadline: [900]
reference: greedy_nearest
policies:
  - {name: greedy_nearest}
  - {name: guerrero_oliver, interference: polynomial, model: learning/models/tuned/guerrero_oliver_full.model.yaml}
seeds: [7100000, 7100001, 7100002, 7100003, 7100004, 7100005, 7100006, 7100007, 7100008,
        7100009, 7100010, 7100011, 7100012, 7100013, 7100014, 7100015]
