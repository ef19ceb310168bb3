# A short route for the CLI tests of `vsnav run`: short_mission's room with a second poster on the side wall, a
# key view facing it 0.7 m from the start, then the goal 2 m in front of the first poster; the posters' sizes known
# (PnP: a key view's pose in metres for the pass). Its teach path drives the same route for `vsnav teach`.
name: short_route
world:
  walls: [[[-1.0, -2.0], [4.0, -2.0], [4.0, 2.0], [-1.0, 2.0], [-1.0, -2.0]]]
  posters:
    - {id: goal, image: procedural:7, center: [4.0, 0.0, 1.2], facing_deg: 180}
    - {id: side, image: procedural:9, center: [2.6, 2.0, 1.2], facing_deg: -90}
robot:
  start: {x: 0.6, y: 0.1, heading_deg: 30}
mission:
  route:
    - {landmark: side, goal: {x: 1.3, y: 0.3, heading_deg: 40}}
    - {landmark: goal, goal: {x: 2.0, y: 0.0, heading_deg: 0}}
  teach_path: [[1.3, 0.3, 40], [2.0, 0.0, 0]]  # `vsnav teach`: stop and look at the side poster, then to the goal
  timeout_s: 60
navigator:
  memory: {model: known-target}
