# The thesis experiment (thesis_experiment.yaml) with the thesis robot's stereo pair: the servoing camera is the
# left one of a rectified pair with a 12 cm baseline, and the navigator measures its motion by stereo visual
# odometry (THESIS §7, Appendix B.6), falling back on the wheels for the pairs it cannot measure. While the
# poster is out of sight around the box, the virtual target is moved by the stereo motion instead of the
# wheels'. docs/navigation.md compares the two on this room ("Stereo visual odometry").
#
# Visual odometry needs texture, and the simulator's walls are smooth: in the bare room the camera sees nothing
# but plain wall while the poster is out of sight, and every pair then falls back on the wheels. So the walls
# carry pictures (other posters, as a real room has pictures, shelves and doors); the goal poster is the same.
name: thesis_experiment_stereo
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
    # Pictures on the walls: texture for the visual odometry, not targets.
    - {id: right_near, image: procedural:11, size: [1.2, 0.9], center: [2.5, -2.5, 1.1], facing_deg: 90}
    - {id: right_far, image: procedural:12, size: [1.2, 0.9], center: [5.0, -2.5, 1.1], facing_deg: 90}
    - {id: left_near, image: procedural:13, size: [1.2, 0.9], center: [2.5, 3.5, 1.1], facing_deg: -90}
    - {id: left_far, image: procedural:14, size: [1.2, 0.9], center: [5.0, 3.5, 1.1], facing_deg: -90}
    - {id: far_right, image: procedural:15, size: [1.2, 0.9], center: [7.0, -1.5, 1.1], facing_deg: 180}
    - {id: far_left, image: procedural:16, size: [1.0, 0.9], center: [7.0, 2.7, 1.1], facing_deg: 180}
  obstacles:
    - box: {center: [3.6, 0.1], size: [0.5, 0.8], yaw_deg: 0, height: 0.5}
robot:
  start: {x: 2.0, y: -0.1, heading_deg: 4}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
sensors:
  stereo: {baseline: 0.12}
mission:
  landmark: goal
  goal: {x: 5.2, y: 0.3, heading_deg: 0}
  timeout_s: 180
navigator:
  motion: stereo
