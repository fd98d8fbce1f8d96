# Route annotations for KITTI sequence 19: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '19'
made_by:
  command: kitti-lang annotate --seq 19 --seed 0
  road_graph: twin 19-c43bbf8561c58735 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped: []
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 19-r01
  start_frame: 41
  end_frame: 363
  instruction: Go down this road and take a left at the next intersection, after that take the first right, and you're there.
  encoding:
  - L
  - R
  waypoints:
  - frame: 245
    x: 176.18
    y: 92.52
    token: L
    junction: 1
  - frame: 344
    x: 173.31
    y: 168.75
    token: R
    junction: 2
  - frame: 363
    x: 187.88
    y: 174.77
    token: null
    junction: null
  turns: 2
  length_m: 270.8
- id: 19-r02
  start_frame: 681
  end_frame: 914
  instruction: Go down this road and hang a right at the first opportunity and then skip the first right and take the next
    one.
  encoding:
  - R
  - NR
  - R
  waypoints:
  - frame: 778
    x: 365.88
    y: 74.48
    token: R
    junction: 5
  - frame: 834
    x: 380.45
    y: 20.91
    token: NR
    junction: 32
  - frame: 888
    x: 382.87
    y: -16.68
    token: R
    junction: 6
  - frame: 914
    x: 365.79
    y: -30.75
    token: null
    junction: null
  turns: 2
  length_m: 158.6
- id: 19-r03
  start_frame: 991
  end_frame: 1727
  instruction: Please take a right at the third traffic light and then go left at the lights
  encoding:
  - TNR
  - TNR
  - TR
  - TL
  waypoints:
  - frame: 1095
    x: 308.78
    y: -211.23
    token: TNR
    junction: 36
  - frame: 1317
    x: 401.42
    y: -432.16
    token: TNR
    junction: 42
  - frame: 1599
    x: 557.99
    y: -546.25
    token: TR
    junction: 7
  - frame: 1709
    x: 549.26
    y: -626.35
    token: TL
    junction: 8
  - frame: 1727
    x: 564.91
    y: -630.35
    token: null
    junction: null
  turns: 2
  length_m: 665.1
- id: 19-r04
  start_frame: 2165
  end_frame: 3025
  instruction: Please take the third right. Then take a left at the second traffic light. Stop after the turn.
  encoding:
  - NR
  - NR
  - R
  - TNL
  - TL
  waypoints:
  - frame: 2265
    x: 868.77
    y: -452.26
    token: NR
    junction: 58
  - frame: 2605
    x: 849.81
    y: -163.39
    token: NR
    junction: 66
  - frame: 2690
    x: 845.56
    y: -106.67
    token: R
    junction: 10
  - frame: 2765
    x: 906.79
    y: -103.67
    token: TNL
    junction: 68
  - frame: 3000
    x: 1115.76
    y: -88.14
    token: TL
    junction: 11
  - frame: 3025
    x: 1112.08
    y: -66.66
    token: null
    junction: null
  turns: 2
  length_m: 716.4
- id: 19-r05
  start_frame: 3026
  end_frame: 3438
  instruction: Okay, skip the first four lefts and take the next one, and you're there.
  encoding:
  - NL
  - NL
  - NL
  - NL
  - L
  waypoints:
  - frame: 3058
    x: 1105.8
    y: -31.49
    token: NL
    junction: 74
  - frame: 3125
    x: 1093.79
    y: 41.4
    token: NL
    junction: 77
  - frame: 3282
    x: 1071.3
    y: 195.47
    token: NL
    junction: 81
  - frame: 3357
    x: 1066.26
    y: 267.85
    token: NL
    junction: 83
  - frame: 3415
    x: 1054.54
    y: 294.14
    token: L
    junction: 12
  - frame: 3438
    x: 1033.2
    y: 296.86
    token: null
    junction: null
  turns: 1
  length_m: 393.0
- id: 19-r06
  start_frame: 3744
  end_frame: 4686
  instruction: Take the fifth left. Then take a left at the next intersection, after that take the first left. That's it.
  encoding:
  - NL
  - NL
  - NL
  - NL
  - L
  - L
  - L
  waypoints:
  - frame: 3790
    x: 688.03
    y: 250.99
    token: NL
    junction: 92
  - frame: 3853
    x: 625.17
    y: 238.3
    token: NL
    junction: 95
  - frame: 4252
    x: 284.21
    y: 215.25
    token: NL
    junction: 3
  - frame: 4360
    x: 192.44
    y: 177.27
    token: NL
    junction: 30
  - frame: 4419
    x: 166.18
    y: 155.43
    token: L
    junction: 2
  - frame: 4521
    x: 185.19
    y: 87.75
    token: L
    junction: 1
  - frame: 4661
    x: 297.68
    y: 100.24
    token: L
    junction: 4
  - frame: 4686
    x: 298.05
    y: 122.16
    token: null
    junction: null
  turns: 3
  length_m: 811.5
- id: 19-r07
  start_frame: 4687
  end_frame: 4843
  instruction: Go down this road and take the second left.
  encoding:
  - NL
  - L
  waypoints:
  - frame: 4724
    x: 296.49
    y: 163.69
    token: NL
    junction: 101
  - frame: 4818
    x: 284.16
    y: 214.85
    token: L
    junction: 3
  - frame: 4843
    x: 262.44
    y: 210.4
    token: null
    junction: null
  turns: 1
  length_m: 123.2
