format: mrta-intergroup-model/1
description: capacity factor of a group beside other groups (shared depot and paths),
  fitted on this world
features:
- robots
- robots_aligned
- robots_own_near
coefficients:
- 0.018745878538108204
- -0.026454056195635865
- -0.02545840983413924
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
    runs/intergroup/REPORT.md --table runs/intergroup/measurements.csv
  date: '2026-12-14'
  fit:
    rows: 861
    rmse: 0.027372966083537856
    r2: 0.00863598781601993
  mean_factor:
  - config: 2+2+2
    distance: 150.0
    factor: 0.9877535159452795
  - config: 2+2+2
    distance: 250.0
    factor: 0.9974314665555306
  - config: 2+2+2
    distance: 350.0
    factor: 0.9927029181560078
  - config: 2+2+2+2
    distance: 150.0
    factor: 0.9835389170159966
  - config: 2+2+2+2
    distance: 250.0
    factor: 0.9946280593325877
  - config: 2+2+2+2
    distance: 350.0
    factor: 0.9932080571336594
  - config: 2+4
    distance: 150.0
    factor: 0.9962497627776904
  - config: 2+4
    distance: 250.0
    factor: 0.9959951474156933
  - config: 2+4
    distance: 350.0
    factor: 0.9958841951737488
  - config: 3+3
    distance: 150.0
    factor: 1.008396401693747
  - config: 3+3
    distance: 250.0
    factor: 0.9947146118526631
  - config: 3+3
    distance: 350.0
    factor: 0.9996595693051998
  - config: 3+3+3
    distance: 150.0
    factor: 1.0086051549689286
  - config: 3+3+3
    distance: 250.0
    factor: 0.9921881248582575
  - config: 3+3+3
    distance: 350.0
    factor: 0.9952095114051455
  - config: 5+3
    distance: 150.0
    factor: 0.9936361430824311
  - config: 5+3
    distance: 250.0
    factor: 0.9883043554506435
  - config: 5+3
    distance: 350.0
    factor: 0.9964275678300676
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
      mean: 0.18079742646313526
      ci95: 0.04293771659879426
    with:
      mean: 0.1742076623286042
      ci95: 0.025331699732189975
    difference:
      mean: -0.006589764134531037
      ci95: 0.029313983181498367
    tasks_finished:
      without: 82.66666666666667
      with: 82.16666666666667
    mean_coalition:
      without: 3.8815649769912217
      with: 3.898526107949728
  - deadline: 1200
    seeds:
    - 100
    - 101
    - 102
    - 103
    - 104
    - 105
    without:
      mean: 0.38960743407528886
      ci95: 0.06868112542778752
    with:
      mean: 0.4389198524397046
      ci95: 0.04259854232244088
    difference:
      mean: 0.04931241836441582
      ci95: 0.07419509619817403
    tasks_finished:
      without: 77.33333333333333
      with: 79.33333333333333
    mean_coalition:
      without: 3.127844905390708
      with: 3.1089070961239513
