# The case the spherical features exist for (THESIS §8, issue #8): the four-step switching scheme from a start
# 1.5 m off the goal axis. Step 1 turns the robot to face the axis (90° from the poster, which leaves the
# 60° field of view), step 2 drives straight onto the axis, past the poster's lines of sight: the virtual
# target's corners go through the camera's image plane and behind it (Z ≤ 0 in the optical frame), where a
# perspective image point x = X/Z does not exist. Step 3 turns back to the poster, step 4 drives along the
# axis to the goal, past a low box that lies across the straight way from start to goal.
#   vsnav run scenarios/target_behind_camera.yaml                                          (perspective: stuck)
#   vsnav run scenarios/target_behind_camera.yaml --set navigator.servo.features=spherical (reaches the goal)
name: target_behind_camera
world:
  wall_height: 2.5
  walls:
    - [[7.0, 1.9], [7.0, 3.5], [0.0, 3.5], [0.0, -2.5], [7.0, -2.5], [7.0, 1.0]]
    - [[7.0, 1.0], [8.5, 1.0], [8.5, 1.9], [7.0, 1.9]]
  posters:
    - id: goal
      image: procedural:7
      size: [0.558, 0.735]
      center: [7.0, 0.3, 1.2]
      facing_deg: 180
  obstacles:
    # Across the straight way from start to goal, beside the scheme's L-shaped path (0.5 m from step 4's line).
    - box: {center: [4.0, -0.5], size: [0.6, 0.6], yaw_deg: 0, height: 0.5}
robot:
  start: {x: 2.0, y: -1.2, heading_deg: 10}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
mission:
  landmark: goal
  goal: {x: 5.2, y: 0.3, heading_deg: 0}
  timeout_s: 240
navigator:
  servo:
    law: sibvs-switching
