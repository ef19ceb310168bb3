# A 2 m wide corridor with a post (0.25 m across) in it and the poster on its end wall; the robot starts 0.25 m
# from a side wall.
name: narrow_corridor
world:
  walls:
    - [[-1.0, -1.0], [11.0, -1.0], [11.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]]
  posters:
    - {id: goal, image: procedural:31, size: [0.558, 0.735], center: [11.0, 0.0, 1.2], facing_deg: 180}
  obstacles:
    - cylinder: {center: [5.0, 0.0], radius: 0.125, height: 1.0}
robot:
  start: {x: 1.0, y: -0.5, heading_deg: 0}
mission:
  landmark: goal
  goal: {x: 9.0, y: 0.0, heading_deg: 0}
