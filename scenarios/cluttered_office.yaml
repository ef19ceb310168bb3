# An office 10 m × 9 m: two desks end to end across the way with 0.72 m between them, shelves along the walls, a
# post, a chair and a bin; the poster on the far wall, its goal 2.75 m in front of it and 1.3 m from a side wall.
name: cluttered_office
world:
  walls:
    - [[0.0, -4.5], [9.9, -4.5], [9.9, 4.5], [0.0, 4.5], [0.0, -4.5]]
  posters:
    - {id: goal, image: procedural:25, size: [0.528, 0.695], center: [9.9, -3.0, 1.2], facing_deg: 180}
  obstacles:
    - box: {center: [3.42, -2.13], size: [1.03, 0.66], yaw_deg: 55.3, height: 0.75}
    - box: {center: [4.42, -0.70], size: [1.03, 0.66], yaw_deg: 55.3, height: 0.75}
    - box: {center: [2.7, -4.29], size: [1.4, 0.4], yaw_deg: 0, height: 1.8}
    - box: {center: [4.9, -4.27], size: [1.8, 0.45], yaw_deg: 0, height: 1.8}
    - box: {center: [5.6, 4.3], size: [1.45, 0.35], yaw_deg: 0, height: 1.8}
    - box: {center: [8.2, 4.28], size: [1.2, 0.4], yaw_deg: 0, height: 1.8}
    - cylinder: {center: [1.61, -0.92], radius: 0.09, height: 2.5}
    - box: {center: [3.2, 1.9], size: [0.5, 0.5], yaw_deg: 20, height: 0.9}
    - cylinder: {center: [9.55, -1.2], radius: 0.2, height: 0.6}
robot:
  start: {x: 1.1, y: 1.0, heading_deg: -26}
mission:
  landmark: goal
  goal: {x: 7.15, y: -3.2, heading_deg: 5}
