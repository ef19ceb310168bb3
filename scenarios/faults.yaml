# The fault suite (docs/reliability.md, "Sensor faults"): the thesis experiment under each class of sensor fault,
# three noise seeds each. Every run must end without a collision and without a crash, either at the goal or
# FAILED with a reason; `vsnav batch scenarios/faults.yaml --out out/faults` runs it.
scenarios:
  - file: faults_camera_blackout.yaml
    seeds: [0, 1, 2]
  - file: faults_frame_drops.yaml
    seeds: [0, 1, 2]
  - file: faults_laser_dropout.yaml
    seeds: [0, 1, 2]
  - file: faults_laser_stale.yaml
    seeds: [0, 1, 2]
  - file: faults_laser_frozen.yaml
    seeds: [0, 1, 2]
  - file: faults_spurious_returns.yaml
    seeds: [0, 1, 2]
  - file: faults_odometry_slip.yaml
    seeds: [0, 1, 2]
  - file: faults_odometry_drift.yaml
    seeds: [0, 1, 2]
  - file: faults_person.yaml
    seeds: [0, 1, 2]
  - file: faults_person_stays.yaml
    seeds: [0, 1, 2]
  - file: faults_combined.yaml
    seeds: [0, 1, 2]
methods: [full]
