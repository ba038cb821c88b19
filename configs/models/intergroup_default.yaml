format: mrta-intergroup-model/1
description: capacity factor of a group beside other groups (shared depot and paths),
  fitted on this world
features:
- robots
- robots_aligned
- robots_own_near
coefficients:
- 0.30303215915812665
- -0.27900656083396114
- -0.4644618743532023
floor: 0.1
ceiling: 1.0
source:
  scenario: deadline
  teams:
  - '2'
  - '3'
  - '4'
  - '5'
  - 3+3
  - 2+4
  - 5+3
  - 2+2+2
  - 3+3+3
  - 2+2+2+2
  distances:
  - 150.0
  - 250.0
  - 350.0
  seeds:
  - 0
  - 1
  ticks: 10000
  command: mrta fit-intergroup --out configs/models/intergroup_default.yaml --seeds
    0-1 --ticks 10000 --workers 2 --eval-seeds 100-105 --deadlines 900,1200 --report
    runs/intergroup/REPORT.md
  date: '2026-12-14'
  fit:
    rows: 735
    rmse: 0.0451735249526368
    r2: 0.3383499760538642
  mean_factor:
  - config: 2+2+2
    distance: 150.0
    factor: 0.9554230523821273
  - config: 2+2+2
    distance: 250.0
    factor: 0.9506407133390822
  - config: 2+2+2
    distance: 350.0
    factor: 0.9741289638312295
  - config: 2+2+2+2
    distance: 150.0
    factor: 0.9188133466330825
  - config: 2+2+2+2
    distance: 250.0
    factor: 0.937167510960454
  - config: 2+2+2+2
    distance: 350.0
    factor: 0.9668445440824496
  - config: 2+4
    distance: 150.0
    factor: 0.9669446808302183
  - config: 2+4
    distance: 250.0
    factor: 0.975751873405038
  - config: 2+4
    distance: 350.0
    factor: 0.974953157004333
  - config: 3+3
    distance: 150.0
    factor: 0.9757882770278729
  - config: 3+3
    distance: 250.0
    factor: 0.9699315601189797
  - config: 3+3
    distance: 350.0
    factor: 0.9901294510262503
  - config: 3+3+3
    distance: 150.0
    factor: 0.9141499081233803
  - config: 3+3+3
    distance: 250.0
    factor: 0.9452942081846541
  - config: 3+3+3
    distance: 350.0
    factor: 0.9655094449217348
  - config: 5+3
    distance: 150.0
    factor: 0.9709329351029103
  - config: 5+3
    distance: 250.0
    factor: 0.9451505090316824
  - config: 5+3
    distance: 350.0
    factor: 0.9662126687366906
  evaluation:
  - deadline: 900
    seeds:
    - 100
    - 101
    - 102
    - 103
    - 104
    - 105
    without:
      mean: 0.4601859070852712
      ci95: 0.0321281551250041
    with:
      mean: 0.6250565286674351
      ci95: 0.05439046655657216
    difference:
      mean: 0.1648706215821639
      ci95: 0.057443078891036746
    tasks_finished:
      without: 113.33333333333333
      with: 118.0
    mean_coalition:
      without: 2.898336886849675
      with: 3.1045696892970285
  - deadline: 1200
    seeds:
    - 100
    - 101
    - 102
    - 103
    - 104
    - 105
    without:
      mean: 0.7748697483649263
      ci95: 0.05683248718082229
    with:
      mean: 0.8865407812609578
      ci95: 0.014991228709812955
    difference:
      mean: 0.11167103289603171
      ci95: 0.07064298843518033
    tasks_finished:
      without: 94.33333333333333
      with: 98.5
    mean_coalition:
      without: 2.170885672222903
      with: 2.3024647590995158
