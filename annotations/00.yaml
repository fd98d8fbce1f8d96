# Route annotations for KITTI sequence 00: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '00'
made_by:
  command: kitti-lang annotate --seq 00 --seed 0
  road_graph: /tmp/klcache-lead/twins/00-12a0427a2afedb83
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
  start_frame: 246
  end_frame: 614
  instruction: Go down this road and hang a left at the first opportunity, after that take a right at the next intersection.
  encoding:
  - L
  - R
  waypoints:
  - frame: 445
    x: 245.17
    y: -56.24
    token: L
    junction: 3
  - frame: 603
    x: 253.44
    y: 14.31
    token: R
    junction: 4
  - frame: 614
    x: 261.98
    y: 14.58
    token: null
    junction: null
  turns: 2
  length_m: 229.6
- id: 00-r03
  start_frame: 615
  end_frame: 1174
  instruction: Please turn left at the next junction, after that take the first left and then go left at the lights
  encoding:
  - L
  - L
  - TL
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
  - frame: 1148
    x: 215.83
    y: 166.1
    token: TL
    junction: 7
  - frame: 1174
    x: 216.02
    y: 144.33
    token: null
    junction: null
  turns: 3
  length_m: 455.6
- id: 00-r04
  start_frame: 1202
  end_frame: 1450
  instruction: Okay, take a right at the next intersection, after that take the first right. That's it.
  encoding:
  - R
  - R
  waypoints:
  - frame: 1290
    x: 238.65
    y: 88.76
    token: R
    junction: 9
  - frame: 1427
    x: 230.53
    y: 14.96
    token: R
    junction: 4
  - frame: 1450
    x: 208.7
    y: 14.36
    token: null
    junction: null
  turns: 2
  length_m: 148.3
- id: 00-r05
  start_frame: 1451
  end_frame: 2151
  instruction: Take the second left. Then skip the first two lefts and take the next one, after that take a left at the next
    intersection. Stop after the turn.
  encoding:
  - NL
  - L
  - NL
  - NL
  - L
  - L
  waypoints:
  - frame: 1480
    x: 173.05
    y: 12.33
    token: NL
    junction: 51
  - frame: 1574
    x: 91.14
    y: -3.55
    token: L
    junction: 1
  - frame: 1650
    x: 85.51
    y: -65.57
    token: NL
    junction: 2
  - frame: 1900
    x: 10.23
    y: -250.11
    token: NL
    junction: 55
  - frame: 1976
    x: 19.14
    y: -278.85
    token: L
    junction: 10
  - frame: 2137
    x: 151.52
    y: -282.23
    token: L
    junction: 11
  - frame: 2151
    x: 156.88
    y: -271.72
    token: null
    junction: null
  turns: 3
  length_m: 580.4
- id: 00-r06
  start_frame: 2411
  end_frame: 2723
  instruction: Okay, skip the first right and take the next one
  encoding:
  - NR
  - R
  waypoints:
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
  turns: 1
  length_m: 259.4
- id: 00-r07
  start_frame: 2724
  end_frame: 3320
  instruction: Turn right at the second opportunity, after that turn left at the second opportunity, then take the second
    right. Stop after the turn.
  encoding:
  - NR
  - R
  - NL
  - L
  - NR
  - R
  waypoints:
  - frame: 2756
    x: 456.62
    y: -99.85
    token: NR
    junction: 61
  - frame: 2885
    x: 474.74
    y: -187.77
    token: R
    junction: 14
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
  turns: 3
  length_m: 507.0
- id: 00-r08
  start_frame: 3354
  end_frame: 3473
  instruction: Go down this road and turn left at the next junction, and you're there.
  encoding:
  - L
  waypoints:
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
  turns: 1
  length_m: 70.7
- id: 00-r09
  start_frame: 3483
  end_frame: 3571
  instruction: Please take the first right. Stop after the turn.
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
- id: 00-r10
  start_frame: 3572
  end_frame: 4004
  instruction: Take the first left, after that turn left at the second opportunity. Stop after the turn.
  encoding:
  - L
  - NL
  - L
  waypoints:
  - frame: 3700
    x: 376.14
    y: 32.44
    token: L
    junction: 5
  - frame: 3859
    x: 366.4
    y: 197.69
    token: NL
    junction: 6
  - frame: 3983
    x: 359.33
    y: 268.9
    token: L
    junction: 18
  - frame: 4004
    x: 337.51
    y: 270.8
    token: null
    junction: null
  turns: 2
  length_m: 390.9
- id: 00-r11
  start_frame: 4155
  end_frame: 4442
  instruction: Skip the first left and take the next one. Stop after the turn.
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
