format: mrta-intergroup-model/1
description: capacity factor of a group beside other groups (shared depot and paths),
  fitted on this world
features:
- robots
- robots_aligned
- robots_own_near
coefficients:
- -0.00900294994607182
- -0.017151162372878618
- 0.01589374940445962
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
    rows: 856
    rmse: 0.02807242542739503
    r2: 0.020936945530017792
  mean_factor:
  - config: 2+2+2
    distance: 150.0
    factor: 0.9969051066889447
  - config: 2+2+2
    distance: 250.0
    factor: 0.9913294701590828
  - config: 2+2+2
    distance: 350.0
    factor: 0.9958432818073817
  - config: 2+2+2+2
    distance: 150.0
    factor: 0.9925251839515385
  - config: 2+2+2+2
    distance: 250.0
    factor: 0.9846662884351601
  - config: 2+2+2+2
    distance: 350.0
    factor: 0.9903191092193698
  - config: 2+4
    distance: 150.0
    factor: 1.0022437959823616
  - config: 2+4
    distance: 250.0
    factor: 0.994452991204916
  - config: 2+4
    distance: 350.0
    factor: 0.9991129958773278
  - config: 3+3
    distance: 150.0
    factor: 1.0097277557986495
  - config: 3+3
    distance: 250.0
    factor: 0.9970381190031389
  - config: 3+3
    distance: 350.0
    factor: 0.9941514068588395
  - config: 3+3+3
    distance: 150.0
    factor: 0.9990503525277883
  - config: 3+3+3
    distance: 250.0
    factor: 0.9917827405584619
  - config: 3+3+3
    distance: 350.0
    factor: 0.9861147448919433
  - config: 5+3
    distance: 150.0
    factor: 0.9919300889625364
  - config: 5+3
    distance: 250.0
    factor: 0.9967148915993111
  - config: 5+3
    distance: 350.0
    factor: 0.9966308096916592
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
      mean: 0.28340502414051294
      ci95: 0.04557424278312824
    with:
      mean: 0.31359328445668994
      ci95: 0.03796170973512088
    difference:
      mean: 0.03018826031617706
      ci95: 0.06910895399292477
    tasks_finished:
      without: 82.16666666666667
      with: 83.83333333333333
    mean_coalition:
      without: 6.400748891405601
      with: 6.4124232613941246
  - deadline: 1200
    seeds:
    - 100
    - 101
    - 102
    - 103
    - 104
    - 105
    without:
      mean: 0.5734352550686763
      ci95: 0.09199473892232489
    with:
      mean: 0.6271115048945818
      ci95: 0.07375762806966613
    difference:
      mean: 0.053676249825905464
      ci95: 0.04043470116275274
    tasks_finished:
      without: 83.33333333333333
      with: 86.33333333333333
    mean_coalition:
      without: 5.113267378688108
      with: 4.944887497779392
