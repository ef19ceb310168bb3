# corridor_39 of `vsnav batch --random 67 --layout corridor` (`vsnav world --random 39 --layout corridor --save-scenario`):
# a cylinder 0.73 m above the wall and 0.73 m from the corner of a box on the wall beyond it, across the way
# (IndoorMission.TurnedRoundInAGapTheRobotDoesNotHeadBackIntoIt).
name: corridor_39
world:
  wall_height: 2.5
  texture_seed: 39
  walls:
    - [[0, -1.0025297173181098], [10.115269077039454, -1.0025297173181098], [10.115269077039454, 1.0025297173181098], [0, 1.0025297173181098], [0, -1.0025297173181098]]
  posters:
    - id: goal
      image: procedural:39
      size: [0.7180125173239245, 0.9457691760449541]
      center: [10.115269077039454, -0.039344241697367166, 1.0632087337939031]
      facing_deg: 180
  obstacles:
    - cylinder: {center: [5.591529147223364, 0.6560983746700042], radius: 0.12537535061294028, height: 1}
    - cylinder: {center: [4.8861030758232875, -0.14973195375228832], radius: 0.12229926446821333, height: 1}
    - box: {center: [5.9423496135415546, -0.765866516739266], size: [0.6008444518761781, 0.4333264011576875], yaw_deg: -0, height: 0.8144175682637578}
robot:
  start: {x: 1.1761792195966623, y: 0.33509674749237883, heading_deg: -6.586181583060152}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
sensors:
  camera: {width: 640, height: 480, hfov_deg: 60, rate_hz: 15, mount: {x: 0.1, y: 0, z: 0.9}, noise_sigma: 2, shutter_time: 0.01, exposure: 1, exposure_jitter: 0}
  laser: {fov_deg: 240, beams: 682, range_min: 0.02, range_max: 5, rate_hz: 10, mount: {x: 0.15, y: 0, z: 0.3}, range_sigma: 0.01, outlier_rate: 0.002}
  odometry: {rate_hz: 50, v_sigma: 0.02, w_sigma: 0.02, wheel_radius_error: 0.01, track_width_error: 0.01}
mission:
  landmark: goal
  goal: {x: 7.447582418014706, y: -0.12978371967280944, heading_deg: 2.061714998426735}
  timeout_s: 180
  goal_tolerance_m: 0.3
