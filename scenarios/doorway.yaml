# Two rooms joined by a door 1.0 m wide in a 0.1 m thick wall, the poster in the second room and a bin just behind
# the door, to one side of the way: the robot must pass the door with its margin and then go round the bin.
name: doorway
world:
  walls:
    - [[0.0, -2.5], [9.0, -2.5], [9.0, 2.5], [0.0, 2.5], [0.0, -2.5]]
    - [[3.95, -2.5], [4.05, -2.5], [4.05, -0.5], [3.95, -0.5], [3.95, -2.5]]
    - [[3.95, 0.5], [4.05, 0.5], [4.05, 2.5], [3.95, 2.5], [3.95, 0.5]]
  posters:
    - {id: goal, image: procedural:41, size: [0.558, 0.735], center: [9.0, 0.3, 1.2], facing_deg: 180}
  obstacles:
    - cylinder: {center: [5.2, 0.45], radius: 0.25, height: 0.8}
robot:
  start: {x: 1.5, y: -0.1, heading_deg: 4}
mission:
  landmark: goal
  goal: {x: 6.6, y: 0.3, heading_deg: 0}
