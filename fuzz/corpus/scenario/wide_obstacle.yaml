# A 2.4 m wide obstacle across the way: going round it takes the robot far to one side and keeps the
# poster out of view for a long stretch, which tests the estimation of the lost target.
name: wide_obstacle
world:
  walls:
    - [[-1.0, -4.0], [10.0, -4.0], [10.0, 4.0], [-1.0, 4.0], [-1.0, -4.0]]
  posters:
    - {id: goal, image: procedural:21, size: [0.558, 0.735], center: [10.0, 0.2, 1.2], facing_deg: 180}
  obstacles:
    - box: {center: [4.0, 0.0], size: [0.6, 2.4], yaw_deg: 0, height: 0.7}
robot:
  start: {x: 0.5, y: 0.0, heading_deg: 2}
mission:
  landmark: goal
  goal: {x: 8.0, y: 0.2, heading_deg: 0}
