# doorway_7 of `vsnav batch --random 67 --layout doorway` (`vsnav world --random 7 --layout doorway --save-scenario`):
# a box against the wall just past the door, 0.54 m below its jamb (IndoorMission.AGapBetweenADoorsJambAndABoxBelowIt…).
name: doorway_7
world:
  wall_height: 2.5
  texture_seed: 7
  walls:
    - [[0, -2.0501724435178494], [7.67108142987254, -2.0501724435178494], [7.67108142987254, 2.0501724435178494], [0, 2.0501724435178494], [0, -2.0501724435178494]]
    - [[3.5346389792180015, -2.0501724435178494], [3.634638979218001, -2.0501724435178494], [3.634638979218001, -1.1643458239366524], [3.5346389792180015, -1.1643458239366524], [3.5346389792180015, -2.0501724435178494]]
    - [[3.5346389792180015, -0.2272415559235324], [3.634638979218001, -0.2272415559235324], [3.634638979218001, 2.0501724435178494], [3.5346389792180015, 2.0501724435178494], [3.5346389792180015, -0.2272415559235324]]
  posters:
    - id: goal
      image: procedural:7
      size: [0.5760641960631688, 0.7587942367498729]
      center: [7.67108142987254, -0.9615808438258568, 1.2667858928686107]
      facing_deg: 180
  obstacles:
    - box: {center: [4.238268704977835, -1.8559857435312876], size: [0.8517134747170831, 0.34837339997312355], yaw_deg: -0, height: 1.049371410935949}
    - box: {center: [2.739660962755525, 1.827804250424374], size: [1.1352998328015689, 0.40473638618695046], yaw_deg: -0, height: 0.5291516891901098}
robot:
  start: {x: 1.2292019648186046, y: -0.4613571809880169, heading_deg: -5.497338953376827}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
sensors:
  camera: {width: 640, height: 480, hfov_deg: 60, rate_hz: 15, mount: {x: 0.1, y: 0, z: 0.9}, noise_sigma: 2, shutter_time: 0.01, exposure: 1, exposure_jitter: 0}
  laser: {fov_deg: 240, beams: 682, range_min: 0.02, range_max: 5, rate_hz: 10, mount: {x: 0.15, y: 0, z: 0.3}, range_sigma: 0.01, outlier_rate: 0.002}
  odometry: {rate_hz: 50, v_sigma: 0.02, w_sigma: 0.02, wheel_radius_error: 0.01, track_width_error: 0.01}
mission:
  landmark: goal
  goal: {x: 5.028951431007452, y: -0.9615547586587769, heading_deg: -7.715001249876108}
  timeout_s: 180
  goal_tolerance_m: 0.3
