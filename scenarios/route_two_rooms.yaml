# A route of two key views through two rooms joined by a door 1.0 m wide: first to a sign beside the door in the
# first room, then through the door, round a bin just behind it, to the poster at the far end of the second room.
# The second landmark is out of view at the first key view: the robot turns towards it on the taught pose. The
# landmarks' sizes are known: PnP gives the key views' poses in metres, which the pass at a key view needs (d*
# from odometry is not measured before 0.4 m of travel on a leg).
name: route_two_rooms
world:
  walls:
    - [[0.0, -2.5], [9.0, -2.5], [9.0, 2.5], [0.0, 2.5], [0.0, -2.5]]
    - [[3.95, -2.5], [4.05, -2.5], [4.05, -0.5], [3.95, -0.5], [3.95, -2.5]]
    - [[3.95, 0.5], [4.05, 0.5], [4.05, 2.5], [3.95, 2.5], [3.95, 0.5]]
  posters:
    - {id: sign, image: procedural:12, size: [0.558, 0.735], center: [3.95, 1.5, 1.2], facing_deg: 180}
    - {id: goal, image: procedural:41, size: [0.558, 0.735], center: [9.0, 0.3, 1.2], facing_deg: 180}
  obstacles:
    - cylinder: {center: [5.2, 0.45], radius: 0.25, height: 0.8}
robot:
  start: {x: 0.8, y: -1.2, heading_deg: 40}
mission:
  route:
    - {landmark: sign, goal: {x: 2.0, y: 1.0, heading_deg: 14.4}}
    - {landmark: goal, goal: {x: 6.6, y: 0.3, heading_deg: 0}}
  # `vsnav teach`: the drive that teaches this route from its images (the bin is not there then)
  teach_path: [[2.0, 1.0], [3.0, 0.1], [4.8, 0.1], [6.6, 0.3, 0]]
navigator:
  memory: {model: known-target}
  heading: {forward_speed: 0.2}  # the re-acquisition turn on a free arc: a route passes its key views without standing
