# Route annotations for KITTI sequence 09: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: 09
made_by:
  command: kitti-lang annotate --seq 09 --seed 0
  road_graph: /tmp/klcache-lead/twins/09-c422ba9a64323a40
  poses: gt
routes:
- id: 09-s01
  start_frame: 113
  end_frame: 168
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 153
    x: 104.29
    y: 90.21
    token: NR
    junction: 8
  - frame: 168
    x: 112.06
    y: 104.81
    token: null
    junction: null
  turns: 0
  length_m: 65.7
- id: 09-r01
  start_frame: 205
  end_frame: 744
  instruction: Go down this road and turn right at the fifth opportunity, and you're there.
  encoding:
  - NR
  - NR
  - NR
  - NR
  - R
  waypoints:
  - frame: 322
    x: 234.67
    y: 62.35
    token: NR
    junction: 13
  - frame: 389
    x: 248.48
    y: -0.61
    token: NR
    junction: 16
  - frame: 521
    x: 353.14
    y: -80.37
    token: NR
    junction: 19
  - frame: 587
    x: 420.96
    y: -70.67
    token: NR
    junction: 21
  - frame: 723
    x: 527.5
    y: -83.56
    token: R
    junction: 26
  - frame: 744
    x: 525.63
    y: -105.04
    token: null
    junction: null
  turns: 1
  length_m: 564.2
- id: 09-s04
  start_frame: 864
  end_frame: 1369
  instruction: Keep going straight and don't take the next three lefts.
  encoding:
  - NL
  - NL
  - NL
  waypoints:
  - frame: 908
    x: 484.22
    y: -281.29
    token: NL
    junction: 32
  - frame: 1299
    x: 182.22
    y: -198.14
    token: NL
    junction: 38
  - frame: 1357
    x: 108.24
    y: -159.39
    token: NL
    junction: 40
  - frame: 1369
    x: 95.04
    y: -148.51
    token: null
    junction: null
  turns: 0
  length_m: 549.2
- id: 09-s05
  start_frame: 1370
  end_frame: 1411
  instruction: Keep going straight and don't take the next right.
  encoding:
  - NR
  waypoints:
  - frame: 1400
    x: 62.38
    y: -117.37
    token: NR
    junction: 42
  - frame: 1411
    x: 50.75
    y: -105.74
    token: null
    junction: null
  turns: 0
  length_m: 60.1
