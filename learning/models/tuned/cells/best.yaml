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
  robots.0.count=5,tasks.deadline=600:
    best: ccf-eq2
    heldout:
      ccf-eq2: 3.5
      cts-eq2: 3.5
      cfla-eq2: 1.5
      edf-eq2: 1.125
      threshold_priority-main: 0.75
      response_threshold-main: 0.5
      guerrero_oliver-bins: 0.125
  robots.0.count=10,tasks.deadline=600:
    best: ccf-eq2
    heldout:
      ccf-eq2: 22.875
      guerrero_oliver-bins: 16.5
      threshold_priority-main: 15.625
      cts-eq2: 13.375
      cfla-eq2: 12.375
      edf-eq2: 8.75
      response_threshold-main: 2.75
  robots.0.count=20,tasks.deadline=600:
    best: ccf-eq2
    heldout:
      ccf-eq2: 78.0
      cts-eq2: 71.125
      threshold_priority-main: 70.875
      guerrero_oliver-bins: 53.125
      edf-eq2: 41.75
      cfla-eq2: 38.875
      response_threshold-main: 34.25
  robots.0.count=5,tasks.deadline=900:
    best: cts-eq2
    heldout:
      cts-eq2: 17.125
      ccf-eq2: 14.375
      guerrero_oliver-bins: 9.0
      cfla-eq2: 7.875
      threshold_priority-main: 6.125
      edf-eq2: 5.875
      response_threshold-main: 2.0
  robots.0.count=10,tasks.deadline=900:
    best: ccf-eq2
    heldout:
      ccf-eq2: 94.125
      cfla-eq2: 92.5
      guerrero_oliver-bins: 90.25
      threshold_priority-main: 88.875
      cts-eq2: 88.5
      edf-eq2: 86.75
      response_threshold-main: 30.0
  robots.0.count=20,tasks.deadline=900:
    best: ccf-eq2
    heldout:
      ccf-eq2: 154.25
      cts-eq2: 147.5
      threshold_priority-main: 145.25
      guerrero_oliver-bins: 125.375
      cfla-eq2: 109.375
      edf-eq2: 107.75
      response_threshold-main: 93.0
  robots.0.count=5,tasks.deadline=1200:
    best: guerrero_oliver-bins
    heldout:
      guerrero_oliver-bins: 41.625
      threshold_priority-main: 38.75
      cts-eq2: 37.25
      edf-eq2: 36.625
      ccf-eq2: 36.25
      cfla-eq2: 35.375
      response_threshold-main: 17.75
  robots.0.count=10,tasks.deadline=1200:
    best: ccf-eq2
    heldout:
      ccf-eq2: 118.5
      cts-eq2: 117.75
      threshold_priority-main: 117.625
      guerrero_oliver-bins: 116.875
      edf-eq2: 98.5
      cfla-eq2: 97.875
      response_threshold-main: 91.375
  robots.0.count=20,tasks.deadline=1200:
    best: threshold_priority-main
    heldout:
      threshold_priority-main: 151.25
      ccf-eq2: 141.125
      cts-eq2: 135.375
      guerrero_oliver-bins: 124.125
      response_threshold-main: 110.375
      edf-eq2: 93.125
      cfla-eq2: 92.5
  robots.0.count=5,tasks.deadline=1500:
    best: guerrero_oliver-bins
    heldout:
      guerrero_oliver-bins: 67.625
      cts-eq2: 66.875
      threshold_priority-main: 66.0
      ccf-eq2: 61.75
      cfla-eq2: 53.375
      edf-eq2: 52.625
      response_threshold-main: 45.0
  robots.0.count=10,tasks.deadline=1500:
    best: ccf-eq2
    heldout:
      ccf-eq2: 121.125
      threshold_priority-main: 120.5
      cts-eq2: 117.5
      guerrero_oliver-bins: 114.875
      response_threshold-main: 102.625
      edf-eq2: 83.625
      cfla-eq2: 83.25
  robots.0.count=20,tasks.deadline=1500:
    best: threshold_priority-main
    heldout:
      threshold_priority-main: 151.25
      ccf-eq2: 150.375
      cts-eq2: 129.5
      guerrero_oliver-bins: 120.875
      response_threshold-main: 116.0
      cfla-eq2: 82.0
      edf-eq2: 81.625
