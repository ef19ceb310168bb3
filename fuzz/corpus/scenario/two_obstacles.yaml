# Two boxes one after the other on the way to the poster, far enough apart (3 m) that the robot deals with
# one at a time (THESIS §5 assumes obstacles more than 2 d₊ apart).
name: two_obstacles
world:
  walls:
    - [[-1.0, -3.5], [11.0, -3.5], [11.0, 3.5], [-1.0, 3.5], [-1.0, -3.5]]
  posters:
    - {id: goal, image: procedural:11, size: [0.558, 0.735], center: [11.0, 0.0, 1.2], facing_deg: 180}
  obstacles:
    - box: {center: [2.5, 0.05], size: [0.5, 0.9], yaw_deg: 5, height: 0.6}
    - box: {center: [5.7, -0.15], size: [0.5, 0.9], yaw_deg: -10, height: 0.6}
robot:
  start: {x: 0.0, y: 0.0, heading_deg: 0}
mission:
  landmark: goal
  goal: {x: 9.0, y: 0.0, heading_deg: 0}
