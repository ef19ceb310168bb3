# A short mission for the CLI tests of `vsnav run` and `vsnav batch`: a small room, no obstacle, the poster in
# view from the start, 1.4 m to drive to the goal 2 m in front of it.
name: short_mission
world:
  walls: [[[-1.0, -2.0], [4.0, -2.0], [4.0, 2.0], [-1.0, 2.0], [-1.0, -2.0]]]
  posters:
    - id: goal
      image: procedural:7
      center: [4.0, 0.0, 1.2]
      facing_deg: 180
robot:
  start: {x: 0.6, y: 0.1, heading_deg: 3}
mission:
  landmark: goal
  goal: {x: 2.0, y: 0.0, heading_deg: 0}
  timeout_s: 40
