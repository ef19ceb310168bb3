# A route along a corridor 2 m wide with three rooms off it: past a poster on the corridor's wall, round a cabinet
# in the middle of the corridor and past a second one, then through the third room's door to the poster on its far
# wall. Each room's door is 1.0 m wide in the corridor's north wall; the last key view before the door looks at a
# poster beside it. The posters on the corridor's south wall hang lower (centre 1.0 m): a corridor 2 m wide leaves
# the camera 1.6 m from them.
name: route_corridor
world:
  walls:
    - [[0.0, 0.0], [12.0, 0.0], [12.0, 6.0], [0.0, 6.0], [0.0, 0.0]]
    - [[0.0, 2.0], [1.5, 2.0], [1.5, 2.1], [0.0, 2.1], [0.0, 2.0]]
    - [[2.5, 2.0], [5.5, 2.0], [5.5, 2.1], [2.5, 2.1], [2.5, 2.0]]
    - [[6.5, 2.0], [9.5, 2.0], [9.5, 2.1], [6.5, 2.1], [6.5, 2.0]]
    - [[10.5, 2.0], [12.0, 2.0], [12.0, 2.1], [10.5, 2.1], [10.5, 2.0]]
    - [[3.95, 2.1], [4.05, 2.1], [4.05, 6.0], [3.95, 6.0], [3.95, 2.1]]
    - [[7.95, 2.1], [8.05, 2.1], [8.05, 6.0], [7.95, 6.0], [7.95, 2.1]]
  posters:
    - {id: first, image: procedural:31, size: [0.558, 0.735], center: [4.2, 0.0, 1.0], facing_deg: 90}
    - {id: second, image: procedural:32, size: [0.558, 0.735], center: [8.2, 0.0, 1.0], facing_deg: 90}
    - {id: door, image: procedural:33, size: [0.558, 0.735], center: [11.0, 2.0, 1.0], facing_deg: -90}
    - {id: goal, image: procedural:34, size: [0.558, 0.735], center: [10.0, 6.0, 1.2], facing_deg: -90}
  obstacles:
    - box: {center: [6.0, 1.45], size: [0.6, 0.4], height: 0.9}
robot:
  start: {x: 2.6, y: 1.5, heading_deg: -50}
mission:
  route:
    - {landmark: first, goal: {x: 4.0, y: 1.6, heading_deg: -80}}
    - {landmark: second, goal: {x: 8.0, y: 1.6, heading_deg: -80}}
    - {landmark: door, goal: {x: 10.0, y: 0.9, heading_deg: 60}}
    - {landmark: goal, goal: {x: 10.0, y: 3.8, heading_deg: 90}}
  # `vsnav teach`: the drive that teaches this route, stopping to look at each landmark (no cabinet then)
  teach_path: [[4.0, 1.6, -80], [8.0, 1.6, -80], [10.0, 0.9, 60], [10.0, 3.8, 90]]
  timeout_s: 180
navigator:
  memory: {model: known-target}
  heading: {forward_speed: 0.2}  # the re-acquisition turn on a free arc: a route passes its key views without standing
