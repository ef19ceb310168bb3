# Fault suite (scenarios/faults.yaml, docs/reliability.md): the thesis experiment (thesis_experiment.yaml)
# with a sensor fault. The laser driver hangs for 2 s beside the box behind a live wrapper: the last scan's ranges
# again and again under new stamps; the navigator must see through the stamps (safety.frozen_scans) and stop.
name: faults_laser_frozen
world:
  wall_height: 2.5
  walls:
    # The room, open at the door (x = 7, y from 1.0 to 1.9) ...
    - [[7.0, 1.9], [7.0, 3.5], [0.0, 3.5], [0.0, -2.5], [7.0, -2.5], [7.0, 1.0]]
    # ... into a short corridor behind it.
    - [[7.0, 1.0], [8.5, 1.0], [8.5, 1.9], [7.0, 1.9]]
  posters:
    - id: goal
      image: procedural:7
      size: [0.558, 0.735]
      center: [7.0, 0.3, 1.2]
      facing_deg: 180
  obstacles:
    - box: {center: [3.6, 0.1], size: [0.5, 0.8], yaw_deg: 0, height: 0.5}
robot:
  start: {x: 2.0, y: -0.1, heading_deg: 4}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
mission:
  landmark: goal
  goal: {x: 5.2, y: 0.3, heading_deg: 0}
  timeout_s: 180
faults:
  laser_frozen: {start_s: 1.5, end_s: 3.5}
