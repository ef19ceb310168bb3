# A 2.6 m wide corridor with the poster on its end wall and a cylinder (a bin) in the way: little room to go
# round, walls close on both sides for the laser.
name: corridor
world:
  walls:
    - [[-1.0, -1.3], [13.0, -1.3], [13.0, 1.3], [-1.0, 1.3], [-1.0, -1.3]]
  posters:
    - {id: goal, image: procedural:31, size: [0.558, 0.735], center: [13.0, 0.0, 1.2], facing_deg: 180}
  obstacles:
    - cylinder: {center: [6.0, 0.1], radius: 0.3, height: 0.8}
robot:
  start: {x: 1.0, y: -0.2, heading_deg: 0}
mission:
  landmark: goal
  goal: {x: 11.0, y: 0.0, heading_deg: 0}
