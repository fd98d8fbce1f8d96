# Route annotations for KITTI sequence 11: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '11'
made_by:
  command: kitti-lang annotate --seq 11 --seed 0
  road_graph: twin 11-9c3c00eab40a8899 (cache_dir()/twins)
  poses: semantickitti
  check: kitti_lang.replay.drivable.check_route
  dropped:
  - 11-r01
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 11-s05
  start_frame: 860
  end_frame: 906
  instruction: Keep going straight and don't take the next left.
  encoding:
  - NL
  waypoints:
  - frame: 896
    x: 547.82
    y: -154.73
    token: NL
    junction: 25
  - frame: 906
    x: 556.69
    y: -167.68
    token: null
    junction: null
  turns: 0
  length_m: 64.2
