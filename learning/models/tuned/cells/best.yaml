# Per cell, the per-cell folder whose tuned parameters did best on the held-out
# (selection) seeds, and each folder's held-out objective mean (`mrta tune-grid`).
objective: maximize on_time
heldout_seeds:
- 4000000
- 4000001
- 4000002
- 4000003
- 4000004
- 4000005
- 4000006
- 4000007
scenario: deadline
set: {}
cells:
  robots.0.count=10,tasks.deadline=900:
    best: ccf-eq2
    heldout:
      ccf-eq2: 94.125
      cfla-eq2: 92.5
      guerrero_oliver-bins: 90.25
      threshold_priority-main: 88.875
      cts-eq2: 88.5
      edf-eq2: 86.75
