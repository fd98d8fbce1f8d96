# Route annotations for KITTI sequence 07: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '07'
made_by:
  command: kitti-lang annotate --seq 07 --seed 0
  road_graph: twin 07-d03c559bad0fd15b (cache_dir()/twins)
  poses: gt
routes:
- id: 07-r01
  start_frame: 85
  end_frame: 369
  instruction: Go down this road and take a right at the next intersection, after that take the second left, and you're there.
  encoding:
  - R
  - NL
  - L
  waypoints:
  - frame: 149
    x: 9.02
    y: 75.74
    token: R
    junction: 1
  - frame: 218
    x: 63.48
    y: 80.48
    token: NL
    junction: 14
  - frame: 349
    x: 117.33
    y: 115.42
    token: L
    junction: 2
  - frame: 369
    x: 106.88
    y: 128.01
    token: null
    junction: null
  turns: 2
  length_m: 187.0
- id: 07-r02
  start_frame: 858
  end_frame: 957
  instruction: Please take a left at the next intersection. Stop after the turn.
  encoding:
  - L
  waypoints:
  - frame: 927
    x: -64.8
    y: -3.53
    token: L
    junction: 5
  - frame: 957
    x: -42.79
    y: -2.28
    token: null
    junction: null
  turns: 1
  length_m: 69.4
