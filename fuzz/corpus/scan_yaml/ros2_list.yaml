- header: {stamp: {sec: 12, nanosec: 250000000}, frame_id: base_scan}
  angle_min: -0.5
  angle_increment: 0.25
  range_min: 0.1
  range_max: 10.0
  ranges: [1.0, 2.0, 3.0, 4.0, 5.0]
- stamp: 12.5
  angle_min: -0.5
  angle_increment: 0.25
  range_min: 0.1
  range_max: 10.0
  ranges: [1.0, .inf, 3.0, -.inf, 5.0]
