# Route annotations for KITTI sequence 08: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: 08
made_by:
  command: kitti-lang annotate --seq 08 --seed 0
  road_graph: twin 08-03176b4cf00b620e (cache_dir()/twins)
  poses: gt
routes:
- id: 08-r01
  start_frame: 425
  end_frame: 755
  instruction: Okay, take a right at the next intersection, after that take a left at the signal. That's it.
  encoding:
  - R
  - TL
  waypoints:
  - frame: 503
    x: 79.65
    y: 377.35
    token: R
    junction: 3
  - frame: 731
    x: 97.31
    y: 207.04
    token: TL
    junction: 4
  - frame: 755
    x: 119.31
    y: 207.14
    token: null
    junction: null
  turns: 2
  length_m: 266.1
- id: 08-r02
  start_frame: 756
  end_frame: 1118
  instruction: Go down this road and turn left at the next junction and then turn right at the next junction, then hang a
    right at the first opportunity. That's it.
  encoding:
  - L
  - R
  - R
  waypoints:
  - frame: 814
    x: 151.21
    y: 220.59
    token: L
    junction: 5
  - frame: 1017
    x: 155.97
    y: 387.41
    token: R
    junction: 6
  - frame: 1093
    x: 213.17
    y: 380.07
    token: R
    junction: 7
  - frame: 1118
    x: 216.08
    y: 357.9
    token: null
    junction: null
  turns: 3
  length_m: 293.3
- id: 08-r03
  start_frame: 1857
  end_frame: 2674
  instruction: Okay, take the second right, then hang a left at the first opportunity, after that take the third right. Stop
    after the turn.
  encoding:
  - NR
  - R
  - L
  - NR
  - NR
  - R
  waypoints:
  - frame: 1897
    x: 69.62
    y: 6.35
    token: NR
    junction: 55
  - frame: 1960
    x: 86.96
    y: -2.62
    token: R
    junction: 10
  - frame: 2192
    x: 101.69
    y: -111.41
    token: L
    junction: 11
  - frame: 2437
    x: 262.12
    y: -107.5
    token: NR
    junction: 80
  - frame: 2547
    x: 303.1
    y: -107.03
    token: NR
    junction: 17
  - frame: 2647
    x: 367.36
    y: -113.04
    token: R
    junction: 12
  - frame: 2674
    x: 368.98
    y: -134.84
    token: null
    junction: null
  turns: 3
  length_m: 476.6
- id: 08-r04
  start_frame: 2961
  end_frame: 4070
  instruction: Go down this road and turn left at the fifth opportunity and then turn right at the third opportunity, and
    you're there.
  encoding:
  - NL
  - NL
  - NL
  - NL
  - L
  - NR
  - NR
  - R
  waypoints:
  - frame: 3218
    x: 179.29
    y: -330.78
    token: NL
    junction: 66
  - frame: 3284
    x: 125.89
    y: -296.88
    token: NL
    junction: 69
  - frame: 3526
    x: 104.17
    y: -229.09
    token: NL
    junction: 71
  - frame: 3601
    x: 177.49
    y: -226.59
    token: NL
    junction: 73
  - frame: 3777
    x: 297.65
    y: -209.5
    token: L
    junction: 14
  - frame: 3877
    x: 292.09
    y: -98.27
    token: NR
    junction: 17
  - frame: 3912
    x: 290.9
    y: -58.96
    token: NR
    junction: 82
  - frame: 4056
    x: 301.16
    y: 11.91
    token: R
    junction: 15
  - frame: 4070
    x: 311.28
    y: 13.09
    token: null
    junction: null
  turns: 2
  length_m: 923.1
