format: mrta-intergroup-model/1
description: capacity factor of a group beside other groups (shared depot and paths),
  fitted on this world
features:
- robots
- robots_aligned
- robots_own_near
coefficients:
- 0.3286175117638219
- -0.25535210686308185
- -0.539357573399444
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
  command: mrta fit-intergroup --out /work/scratch/intergroup/intergroup_default.yaml
    --seeds 0-1 --ticks 10000 --workers 1 --eval-seeds 100-105 --deadlines 900,1200
    --report /work/scratch/intergroup/REPORT.md
  date: '2026-12-18'
  fit:
    rows: 638
    rmse: 0.04004856715833093
    r2: 0.3462986366235328
  mean_factor:
  - config: 2+2+2
    distance: 150.0
    factor: 0.9290494767393571
  - config: 2+2+2
    distance: 250.0
    factor: 0.9717516657394287
  - config: 2+2+2
    distance: 350.0
    factor: 0.9692144468524385
  - config: 2+2+2+2
    distance: 150.0
    factor: 0.91231177051762
  - config: 2+2+2+2
    distance: 250.0
    factor: 0.9461418478939074
  - config: 2+2+2+2
    distance: 350.0
    factor: 0.9725268065409902
  - config: 2+4
    distance: 150.0
    factor: 0.9678013606424494
  - config: 2+4
    distance: 250.0
    factor: 0.9898339099888724
  - config: 2+4
    distance: 350.0
    factor: 0.9929039567675406
  - config: 3+3
    distance: 150.0
    factor: 0.9804441930243171
  - config: 3+3
    distance: 250.0
    factor: 0.9877352277238022
  - config: 3+3
    distance: 350.0
    factor: 0.9869733851663223
  - config: 3+3+3
    distance: 150.0
    factor: 0.9502210064780603
  - config: 3+3+3
    distance: 250.0
    factor: 0.958961538370809
  - config: 3+3+3
    distance: 350.0
    factor: 0.9721134312464876
  - config: 5+3
    distance: 150.0
    factor: 0.9596570082724968
  - config: 5+3
    distance: 250.0
    factor: 0.9736430088312116
  - config: 5+3
    distance: 350.0
    factor: 0.9762834453516359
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
      mean: 0.5338940268861236
      ci95: 0.05258764165587959
    with:
      mean: 0.7158013213685205
      ci95: 0.03593653926418396
    difference:
      mean: 0.18190729448239704
      ci95: 0.04764236783362308
    tasks_finished:
      without: 107.33333333333333
      with: 110.83333333333333
    mean_coalition:
      without: 2.8678715210835684
      with: 3.103587963198582
  - deadline: 1200
    seeds:
    - 100
    - 101
    - 102
    - 103
    - 104
    - 105
    without:
      mean: 0.8336026651183026
      ci95: 0.04137266456075768
    with:
      mean: 0.9003993561659732
      ci95: 0.04241600517444114
    difference:
      mean: 0.06679669104767055
      ci95: 0.047379010878721484
    tasks_finished:
      without: 89.0
      with: 92.33333333333333
    mean_coalition:
      without: 2.1337785206269566
      with: 2.243403183885898
