# The poster on a side wall, seen at about 55° from the start: a strongly foreshortened target for detection
# and tracking, and a goal that needs a large turn. A box stands on the straight way.
name: steep_poster
world:
  walls:
    - [[-1.0, -3.0], [9.0, -3.0], [9.0, 3.0], [-1.0, 3.0], [-1.0, -3.0]]
  posters:
    - {id: goal, image: procedural:51, size: [0.558, 0.735], center: [6.0, 3.0, 1.2], facing_deg: -90}
  obstacles:
    - box: {center: [3.4, 0.2], size: [0.5, 0.8], yaw_deg: 20, height: 0.6}
robot:
  start: {x: 1.0, y: -0.6, heading_deg: 40}
mission:
  landmark: goal
  goal: {x: 6.0, y: 1.0, heading_deg: 90}
