# Route annotations for KITTI sequence 15: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '15'
made_by:
  command: kitti-lang annotate --seq 15 --seed 0
  road_graph: twin 15-360695b04e796507 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped:
  - 15-r02
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 15-r01
  start_frame: 30
  end_frame: 492
  instruction: Go down this road and take a right at the next intersection, after that take the first right, and you're there.
  encoding:
  - R
  - R
  waypoints:
  - frame: 283
    x: 171.62
    y: -17.4
    token: R
    junction: 1
  - frame: 479
    x: 158.7
    y: -158.57
    token: R
    junction: 2
  - frame: 492
    x: 152.5
    y: -158.51
    token: null
    junction: null
  turns: 2
  length_m: 308.1
- id: 15-s03
  start_frame: 708
  end_frame: 765
  instruction: Stay on this road, ignore the next right turn.
  encoding:
  - NR
  waypoints:
  - frame: 756
    x: 46.44
    y: -211.65
    token: NR
    junction: 26
  - frame: 765
    x: 46.29
    y: -218.37
    token: null
    junction: null
  turns: 0
  length_m: 49.9
- id: 15-s08
  start_frame: 1270
  end_frame: 1416
  instruction: Just keep straight past the next right.
  encoding:
  - NR
  waypoints:
  - frame: 1362
    x: -162.29
    y: -176.51
    token: NR
    junction: 36
  - frame: 1416
    x: -163.37
    y: -159.53
    token: null
    junction: null
  turns: 0
  length_m: 63.3
- id: 15-s09
  start_frame: 1454
  end_frame: 1539
  instruction: Stay on this road, ignore the next right turn.
  encoding:
  - NR
  waypoints:
  - frame: 1520
    x: -156.17
    y: -84.61
    token: NR
    junction: 38
  - frame: 1539
    x: -154.75
    y: -67.73
    token: null
    junction: null
  turns: 0
  length_m: 65.5
- id: 15-s10
  start_frame: 1640
  end_frame: 1697
  instruction: Just keep straight past the next left.
  encoding:
  - NL
  waypoints:
  - frame: 1680
    x: -102.64
    y: -1.66
    token: NL
    junction: 40
  - frame: 1697
    x: -85.33
    y: -1.66
    token: null
    junction: null
  turns: 0
  length_m: 53.8
