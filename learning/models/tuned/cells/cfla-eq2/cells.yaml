# The cells of this folder, each tuned by `mrta tune` into its sub-folder (written by
# `mrta tune-grid`; read by an experiment's `per_cell: FOLDER`).
format: mrta-cells/1
policy: cfla
space: eq2
fixed: {}
scenario: deadline
set: {}
keys:
- robots.0.count
- tasks.deadline
cells:
- values:
    tasks.deadline: 1200
    robots.0.count: 10
  folder: robots.0.count=10,tasks.deadline=1200
- values:
    tasks.deadline: 1500
    robots.0.count: 10
  folder: robots.0.count=10,tasks.deadline=1500
- values:
    tasks.deadline: 600
    robots.0.count: 10
  folder: robots.0.count=10,tasks.deadline=600
- values:
    tasks.deadline: 900
    robots.0.count: 10
  folder: robots.0.count=10,tasks.deadline=900
- values:
    tasks.deadline: 1200
    robots.0.count: 5
  folder: robots.0.count=5,tasks.deadline=1200
- values:
    tasks.deadline: 900
    robots.0.count: 5
  folder: robots.0.count=5,tasks.deadline=900
