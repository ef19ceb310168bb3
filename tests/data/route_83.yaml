# route_83 of `vsnav batch --random 200 --layout route` (`vsnav world --random 83 --layout route --save-scenario`):
# past the first door, a box between two cylinders about 0.9 m below the wall, gone round over its top: a passage
# narrower than 2 d0
# (RouteMission.InAPassageNarrowerThanTwoEnvelopesTheRobotSlidesAlongTheMargin…).
name: route_83
world:
  wall_height: 2.5
  texture_seed: 83
  walls:
    - [[0, -2.073790586224361], [15.750182252269934, -2.073790586224361], [15.750182252269934, 2.073790586224361], [0, 2.073790586224361], [0, -2.073790586224361]]
    - [[5.347150373790639, -2.073790586224361], [5.447150373790639, -2.073790586224361], [5.447150373790639, -0.02193319433481633], [5.347150373790639, -0.02193319433481633], [5.347150373790639, -2.073790586224361]]
    - [[5.347150373790639, 1.106477925875034], [5.447150373790639, 1.106477925875034], [5.447150373790639, 2.073790586224361], [5.347150373790639, 2.073790586224361], [5.347150373790639, 1.106477925875034]]
    - [[10.81809617656467, -2.073790586224361], [10.91809617656467, -2.073790586224361], [10.91809617656467, 0.5015799162937551], [10.81809617656467, 0.5015799162937551], [10.81809617656467, -2.073790586224361]]
    - [[10.81809617656467, 1.6317872639105273], [10.91809617656467, 1.6317872639105273], [10.91809617656467, 2.073790586224361], [10.81809617656467, 2.073790586224361], [10.81809617656467, 1.6317872639105273]]
  posters:
    - id: door_1
      image: procedural:664
      size: [0.5666811732712888, 0.7464348787713211]
      center: [5.347150373790639, -0.6342855933662135, 1.2717631100170959]
      facing_deg: 180
    - id: door_2
      image: procedural:665
      size: [0.5163987790764482, 0.680202692869515]
      center: [10.81809617656467, -0.35417624155548966, 1.0586273013409913]
      facing_deg: 180
    - id: goal
      image: procedural:666
      size: [0.5043963317418289, 0.664393017616925]
      center: [15.750182252269934, 1.0877629877097283, 1.2599231512697786]
      facing_deg: 180
  obstacles:
    - cylinder: {center: [7.266531584159469, 0.6792331614850852], radius: 0.2028710735688245, height: 0.8}
    - box: {center: [7.367791732094914, 0.8048097372720098], size: [0.5649981270197723, 0.5478675508201507], yaw_deg: 118.0155015118602, height: 0.8}
    - cylinder: {center: [7.414223189201383, 0.7899816811220625], radius: 0.2444703829226863, height: 0.8}
robot:
  start: {x: 1.0781908628059431, y: 0.06413690423583557, heading_deg: -3.833514056391286}
  radius: 0.25
  max_speed: 0.4
  max_turn_rate_deg: 60
sensors:
  camera: {width: 640, height: 480, hfov_deg: 60, rate_hz: 15, mount: {x: 0.1, y: 0, z: 0.9}, noise_sigma: 2, shutter_time: 0.01, exposure: 1, exposure_jitter: 0}
  laser: {fov_deg: 240, beams: 682, range_min: 0.02, range_max: 5, rate_hz: 10, mount: {x: 0.15, y: 0, z: 0.3}, range_sigma: 0.01, outlier_rate: 0.002}
  odometry: {rate_hz: 50, v_sigma: 0.02, w_sigma: 0.02, wheel_radius_error: 0.01, track_width_error: 0.01}
mission:
  route:
    - landmark: door_1
      goal: {x: 3.690249662362958, y: 0.5464744270655836, heading_deg: -32.91135891873265}
    - landmark: door_2
      goal: {x: 9.572672513360988, y: 0.9783250781814664, heading_deg: -47.997866565828204}
    - landmark: goal
      goal: {x: 13.036705259106217, y: 1.0156576289371657, heading_deg: -2.3279961948175725}
  timeout_s: 180
  goal_tolerance_m: 0.3
navigator:
  memory: {model: known-target}
  heading: {forward_speed: 0.2}
