# Route annotations for KITTI sequence 04: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '04'
made_by:
  command: kitti-lang annotate --seq 04 --seed 0
  road_graph: twin 04-3340de247e8ca1e4 (cache_dir()/twins)
  poses: gt
  check: kitti_lang.replay.drivable.check_route
  dropped: []
routes:
- id: 04-s01
  start_frame: 13
  end_frame: 60
  instruction: Go straight on, skip the next left.
  encoding:
  - NL
  waypoints:
  - frame: 48
    x: 66.29
    y: -0.12
    token: NL
    junction: 5
  - frame: 60
    x: 83.1
    y: -0.11
    token: null
    junction: null
  turns: 0
  length_m: 65.8
- id: 04-s02
  start_frame: 88
  end_frame: 175
  instruction: Keep going straight and don't take the next two lefts.
  encoding:
  - NL
  - NL
  waypoints:
  - frame: 124
    x: 169.58
    y: 0.11
    token: NL
    junction: 7
  - frame: 164
    x: 226.59
    y: -0.06
    token: NL
    junction: 9
  - frame: 175
    x: 243.11
    y: -0.09
    token: null
    junction: null
  turns: 0
  length_m: 122.2
- id: 04-s03
  start_frame: 197
  end_frame: 238
  instruction: Just keep straight past the next left.
  encoding:
  - NL
  waypoints:
  - frame: 227
    x: 324.47
    y: -0.54
    token: NL
    junction: 12
  - frame: 238
    x: 342.28
    y: -0.63
    token: null
    junction: null
  turns: 0
  length_m: 65.4
