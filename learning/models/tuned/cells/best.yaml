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
  robots.0.count=20,tasks.deadline=1500:
    best: threshold_priority-main
    heldout:
      threshold_priority-main: 151.25
      guerrero_oliver-bins: 120.875
