# Route annotations for KITTI sequence 02: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '02'
made_by:
  command: kitti-lang annotate --seq 02 --seed 0
  road_graph: /tmp/klcache-lead/twins/02-af6315836227cee8
  poses: gt
routes:
- id: 02-r01
  start_frame: 74
  end_frame: 542
  instruction: Go down this road and turn right at the fourth opportunity, after that take the first left, and you're there.
  encoding:
  - NR
  - NR
  - NR
  - R
  - L
  waypoints:
  - frame: 122
    x: 82.67
    y: -62.41
    token: NR
    junction: 25
  - frame: 198
    x: 60.68
    y: -149.82
    token: NR
    junction: 27
  - frame: 255
    x: -3.5
    y: -182.55
    token: NR
    junction: 29
  - frame: 413
    x: 91.73
    y: -308.58
    token: R
    junction: 33
  - frame: 519
    x: 35.86
    y: -373.86
    token: L
    junction: 3
  - frame: 542
    x: 45.82
    y: -393.14
    token: null
    junction: null
  turns: 2
  length_m: 538.0
- id: 02-r02
  start_frame: 610
  end_frame: 1065
  instruction: Go down this road and turn left at the second opportunity, after that take a left at the next intersection.
  encoding:
  - NL
  - L
  - L
  waypoints:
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
  - frame: 1053
    x: 522.57
    y: -441.46
    token: L
    junction: 5
  - frame: 1065
    x: 517.26
    y: -433.63
    token: null
    junction: null
  turns: 2
  length_m: 470.2
- id: 02-r03
  start_frame: 2027
  end_frame: 2686
  instruction: Go down this road and turn right at the fifth opportunity. Stop after the turn.
  encoding:
  - NR
  - NR
  - NR
  - NR
  - R
  waypoints:
  - frame: 2141
    x: 704.76
    y: -175.56
    token: NR
    junction: 63
  - frame: 2218
    x: 608.41
    y: -161.24
    token: NR
    junction: 65
  - frame: 2266
    x: 545.36
    y: -151.21
    token: NR
    junction: 67
  - frame: 2384
    x: 392.01
    y: -134.81
    token: NR
    junction: 72
  - frame: 2661
    x: 231.03
    y: -194.18
    token: R
    junction: 10
  - frame: 2686
    x: 241.24
    y: -175.17
    token: null
    junction: null
  turns: 1
  length_m: 735.1
- id: 02-r04
  start_frame: 2762
  end_frame: 3829
  instruction: Okay, take the fifth right, after that go straight through one set of lights and turn right at the next signal.
    Stop after the turn.
  encoding:
  - NR
  - NR
  - NR
  - NR
  - R
  - TNR
  - TR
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
  - frame: 3623
    x: 883.6
    y: -387.31
    token: TNR
    junction: 98
  - frame: 3806
    x: 809.18
    y: -550.54
    token: TR
    junction: 102
  - frame: 3829
    x: 789.04
    y: -557.86
    token: null
    junction: null
  turns: 2
  length_m: 1128.6
- id: 02-r05
  start_frame: 3856
  end_frame: 4099
  instruction: Go down this road and take a right at the signal.
  encoding:
  - TR
  waypoints:
  - frame: 4082
    x: 496.11
    y: -591.79
    token: TR
    junction: 14
  - frame: 4099
    x: 489.73
    y: -578.06
    token: null
    junction: null
  turns: 1
  length_m: 281.4
