# Route annotations for KITTI sequence 00: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '00'
made_by:
  command: kitti-lang annotate --seq 00 --seed 0
  road_graph: /tmp/klcache-lead/twins/00-a33c12a74b7c0b1a
  poses: gt
routes:
- id: 00-r01
  start_frame: 18
  end_frame: 245
  instruction: Go down this road and take a right at the next intersection, after that take the first left, and you're there.
  encoding:
  - R
  - L
  waypoints:
  - frame: 127
    x: 89.75
    y: -3.24
    token: R
    junction: 1
  - frame: 227
    x: 101.18
    y: -59.14
    token: L
    junction: 2
  - frame: 245
    x: 113.27
    y: -62.16
    token: null
    junction: null
  turns: 2
  length_m: 155.6
- id: 00-r02
  start_frame: 606
  end_frame: 996
  instruction: Go down this road and take a left at the next intersection and then hang a left at the first opportunity.
  encoding:
  - L
  - L
  waypoints:
  - frame: 760
    x: 375.01
    y: 32.6
    token: L
    junction: 5
  - frame: 970
    x: 353.64
    y: 187.29
    token: L
    junction: 6
  - frame: 996
    x: 331.82
    y: 185.18
    token: null
    junction: null
  turns: 2
  length_m: 315.8
- id: 00-r03
  start_frame: 2066
  end_frame: 2723
  instruction: Okay, turn left at the next junction, then turn right at the third opportunity, after that take the second
    right. Stop after the turn.
  encoding:
  - L
  - NR
  - NR
  - R
  - NR
  - R
  waypoints:
  - frame: 2137
    x: 151.52
    y: -282.23
    token: L
    junction: 11
  - frame: 2265
    x: 200.04
    y: -199.31
    token: NR
    junction: 73
  - frame: 2354
    x: 222.81
    y: -141.11
    token: NR
    junction: 17
  - frame: 2445
    x: 227.65
    y: -70.48
    token: R
    junction: 12
  - frame: 2542
    x: 320.04
    y: -63.92
    token: NR
    junction: 59
  - frame: 2714
    x: 454.65
    y: -64.8
    token: R
    junction: 13
  - frame: 2723
    x: 454.91
    y: -70.5
    token: null
    junction: null
  turns: 3
  length_m: 523.7
- id: 00-r04
  start_frame: 2888
  end_frame: 3320
  instruction: Go down this road and turn left at the second opportunity and then turn right at the second opportunity, and
    you're there.
  encoding:
  - NL
  - L
  - NR
  - R
  waypoints:
  - frame: 3065
    x: 385.27
    y: -176.26
    token: NL
    junction: 65
  - frame: 3126
    x: 371.36
    y: -142.1
    token: L
    junction: 16
  - frame: 3163
    x: 336.38
    y: -143.64
    token: NR
    junction: 67
  - frame: 3294
    x: 223.06
    y: -141.6
    token: R
    junction: 17
  - frame: 3320
    x: 222.21
    y: -119.95
    token: null
    junction: null
  turns: 2
  length_m: 381.9
- id: 00-r05
  start_frame: 3335
  end_frame: 3473
  instruction: Hang a right at the first opportunity, then take the first left, and you're there.
  encoding:
  - R
  - L
  waypoints:
  - frame: 3394
    x: 227.35
    y: -70.46
    token: R
    junction: 12
  - frame: 3448
    x: 245.72
    y: -56.17
    token: L
    junction: 3
  - frame: 3473
    x: 244.75
    y: -34.17
    token: null
    junction: null
  turns: 2
  length_m: 88.1
- id: 00-r06
  start_frame: 3483
  end_frame: 3571
  instruction: Please take a right at the next intersection.
  encoding:
  - R
  waypoints:
  - frame: 3562
    x: 253.79
    y: 14.61
    token: R
    junction: 4
  - frame: 3571
    x: 261.64
    y: 14.83
    token: null
    junction: null
  turns: 1
  length_m: 54.1
- id: 00-r07
  start_frame: 4155
  end_frame: 4442
  instruction: Go down this road and take the second left.
  encoding:
  - NL
  - L
  waypoints:
  - frame: 4270
    x: 59.52
    y: 120.46
    token: NL
    junction: 78
  - frame: 4388
    x: -14.38
    y: 19.78
    token: L
    junction: 19
  - frame: 4442
    x: -2.0
    y: 2.14
    token: null
    junction: null
  turns: 1
  length_m: 299.0
