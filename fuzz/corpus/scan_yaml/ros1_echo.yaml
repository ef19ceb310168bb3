header:
  seq: 12
  stamp: {secs: 1700000000, nsecs: 500000000}
  frame_id: laser
angle_min: -1.5707963267948966
angle_max: 1.5707963267948966
angle_increment: 0.39269908169872414
time_increment: 0.0
scan_time: 0.1
range_min: 0.02
range_max: 5.0
ranges: [1.0, 1.1, .nan, .inf, 2.0, 2.5, 3.0, 0.01, 5.0]
intensities: []
---
header:
  stamp: {secs: 1700000000, nsecs: 600000000}
  frame_id: laser
angle_min: -1.5707963267948966
angle_max: 1.5707963267948966
angle_increment: 0.39269908169872414
range_min: 0.02
range_max: 5.0
ranges: [1.0, 1.1, nan, inf, 2.0, 2.5, 3.0, 0.5, 4.0]
