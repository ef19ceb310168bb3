# A route whose next landmark is behind the robot at the switch: first to a poster on the east wall of a room 8 m
# long, then back to a poster on the west wall, 180° from the first. At the first key view the robot turns round on
# the pose taught between the two, finds the second poster and docks in front of it; a bin stands on the way back.
name: route_turn_back
world:
  walls:
    - [[0.0, -2.5], [8.0, -2.5], [8.0, 2.5], [0.0, 2.5], [0.0, -2.5]]
  posters:
    - {id: east, image: procedural:21, size: [0.558, 0.735], center: [8.0, 0.4, 1.2], facing_deg: 180}
    - {id: west, image: procedural:22, size: [0.558, 0.735], center: [0.0, -0.6, 1.2], facing_deg: 0}
  obstacles:
    - cylinder: {center: [4.0, -0.4], radius: 0.25, height: 0.8}
robot:
  start: {x: 2.0, y: 0.2, heading_deg: 5}
mission:
  route:
    - {landmark: east, goal: {x: 6.0, y: 0.3, heading_deg: 0}}
    - {landmark: west, goal: {x: 2.0, y: -0.6, heading_deg: 180}}
  # `vsnav teach`: the drive that teaches this route (the cylinder is not there then)
  teach_path: [[6.0, 0.3, 0], [2.0, -0.6, 180]]
navigator:
  memory: {model: known-target}
  heading: {forward_speed: 0.2}  # the re-acquisition turn on a free arc: a route passes its key views without standing
