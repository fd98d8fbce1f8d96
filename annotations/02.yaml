# Route annotations for KITTI sequence 02: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '02'
made_by:
  command: kitti-lang annotate --seq 02 --seed 0
  road_graph: twin 02-af6315836227cee8 (cache_dir()/twins)
  poses: gt
  check: kitti_lang.replay.drivable.check_route
  dropped:
  - 02-r04
routes:
- id: 02-r01
  start_frame: 74
  end_frame: 956
  instruction: Go down this road and turn left at the third opportunity, after that take the second left, and you're there.
  encoding:
  - NL
  - NL
  - L
  - NL
  - L
  waypoints:
  - frame: 366
    x: 43.01
    y: -278.03
    token: NL
    junction: 31
  - frame: 413
    x: 91.73
    y: -308.58
    token: NL
    junction: 33
  - frame: 519
    x: 35.86
    y: -373.86
    token: L
    junction: 3
  - frame: 649
    x: 165.36
    y: -392.11
    token: NL
    junction: 35
  - frame: 930
    x: 456.18
    y: -493.67
    token: L
    junction: 4
  - frame: 956
    x: 475.44
    y: -483.0
    token: null
    junction: null
  turns: 2
  length_m: 1002.7
- id: 02-r02
  start_frame: 957
  end_frame: 1347
  instruction: Go down this road and hang a left at the first opportunity, after that turn right at the third opportunity.
  encoding:
  - L
  - NR
  - NR
  - R
  waypoints:
  - frame: 1053
    x: 522.57
    y: -441.46
    token: L
    junction: 5
  - frame: 1103
    x: 494.41
    y: -415.94
    token: NR
    junction: 43
  - frame: 1222
    x: 407.05
    y: -378.68
    token: NR
    junction: 45
  - frame: 1318
    x: 351.03
    y: -329.09
    token: R
    junction: 6
  - frame: 1347
    x: 362.63
    y: -310.96
    token: null
    junction: null
  turns: 2
  length_m: 304.3
- id: 02-r03
  start_frame: 1411
  end_frame: 1832
  instruction: Please take the second left.
  encoding:
  - NL
  - L
  waypoints:
  - frame: 1461
    x: 397.79
    y: -221.0
    token: NL
    junction: 48
  - frame: 1810
    x: 685.8
    y: -363.4
    token: L
    junction: 7
  - frame: 1832
    x: 704.33
    y: -352.96
    token: null
    junction: null
  turns: 1
  length_m: 423.1
- id: 02-r05
  start_frame: 2762
  end_frame: 3368
  instruction: Skip the first four rights and take the next one. That's it.
  encoding:
  - NR
  - NR
  - NR
  - NR
  - R
  waypoints:
  - frame: 2804
    x: 306.76
    y: -75.37
    token: NR
    junction: 76
  - frame: 2856
    x: 369.56
    y: -74.63
    token: NR
    junction: 79
  - frame: 3208
    x: 788.3
    y: -97.99
    token: NR
    junction: 89
  - frame: 3291
    x: 868.13
    y: -138.88
    token: NR
    junction: 91
  - frame: 3341
    x: 878.4
    y: -160.77
    token: R
    junction: 11
  - frame: 3368
    x: 868.08
    y: -180.65
    token: null
    junction: null
  turns: 1
  length_m: 674.2
- id: 02-r06
  start_frame: 3416
  end_frame: 4223
  instruction: Go down this road and turn right at the third opportunity and then go right at the lights, and you're there.
  encoding:
  - NR
  - NR
  - R
  - TR
  waypoints:
  - frame: 3623
    x: 883.6
    y: -387.31
    token: NR
    junction: 98
  - frame: 3976
    x: 603.31
    y: -584.03
    token: NR
    junction: 106
  - frame: 4082
    x: 496.11
    y: -591.79
    token: R
    junction: 14
  - frame: 4200
    x: 456.04
    y: -493.92
    token: TR
    junction: 4
  - frame: 4223
    x: 475.41
    y: -483.21
    token: null
    junction: null
  turns: 2
  length_m: 848.2
