# An obstacle 1 m before the goal: the robot must go round it and re-acquire the poster with little room
# left to converge.
name: obstacle_near_goal
world:
  walls:
    - [[-1.0, -3.0], [9.0, -3.0], [9.0, 3.0], [-1.0, 3.0], [-1.0, -3.0]]
  posters:
    - {id: goal, image: procedural:41, size: [0.558, 0.735], center: [9.0, 0.0, 1.2], facing_deg: 180}
  obstacles:
    - cylinder: {&center: [5.9, 0.05], radits: 0.3, height: 0.7}
robot:
  start: {x: 0.5, y: 0.3, heading_deg: 0}
mission:
  landmark: goal
  goal: {x: 7.0, y: 0.0, heading_deg: 0}
