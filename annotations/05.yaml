# Route annotations for KITTI sequence 05: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '05'
made_by:
  command: kitti-lang annotate --seq 05 --seed 0
  road_graph: twin 05-501ef987fd8a8d74 (cache_dir()/twins)
  poses: gt
  dropped:
  - 05-r02
  check: kitti_lang.replay.drivable.check_route
routes:
- id: 05-s01
  start_frame: 34
  end_frame: 92
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 76
    x: 69.45
    y: 1.5
    token: NR
    junction: 43
  - frame: 92
    x: 86.43
    y: 2.01
    token: null
    junction: null
  turns: 0
  length_m: 61.6
- id: 05-r01
  start_frame: 475
  end_frame: 849
  instruction: Okay, take a left at the next intersection, after that take a right at the signal. That's it.
  encoding:
  - L
  - TR
  waypoints:
  - frame: 557
    x: 155.03
    y: -202.31
    token: L
    junction: 3
  - frame: 820
    x: 182.56
    y: 4.86
    token: TR
    junction: 4
  - frame: 849
    x: 204.45
    y: 5.14
    token: null
    junction: null
  turns: 2
  length_m: 281.7
- id: 05-s05
  start_frame: 1961
  end_frame: 2026
  instruction: Keep going straight and don't take the next right.
  encoding:
  - NR
  waypoints:
  - frame: 2010
    x: -1.6
    y: 244.63
    token: NR
    junction: 34
  - frame: 2026
    x: -15.68
    y: 234.06
    token: null
    junction: null
  turns: 0
  length_m: 66.2
- id: 05-s06
  start_frame: 2202
  end_frame: 2261
  instruction: Keep going straight and don't take the next right.
  encoding:
  - NR
  waypoints:
  - frame: 2245
    x: 2.08
    y: 64.96
    token: NR
    junction: 38
  - frame: 2261
    x: 4.7
    y: 48.13
    token: null
    junction: null
  turns: 0
  length_m: 65.1
- id: 05-s07
  start_frame: 2437
  end_frame: 2493
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 2477
    x: 69.08
    y: 1.29
    token: NR
    junction: 43
  - frame: 2493
    x: 86.2
    y: 1.83
    token: null
    junction: null
  turns: 0
  length_m: 61.2
- id: 05-s08
  start_frame: 2539
  end_frame: 2599
  instruction: Just keep straight past the next left.
  encoding:
  - NL
  waypoints:
  - frame: 2583
    x: 181.93
    y: 4.12
    token: NL
    junction: 4
  - frame: 2599
    x: 199.71
    y: 4.59
    token: null
    junction: null
  turns: 0
  length_m: 64.7
- id: 05-s09
  start_frame: 2600
  end_frame: 2696
  instruction: Stay on this road, ignore the next two right turns.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 2648
    x: 248.47
    y: 5.95
    token: NR
    junction: 5
  - frame: 2678
    x: 282.47
    y: 7.15
    token: NR
    junction: 46
  - frame: 2696
    x: 299.36
    y: 7.85
    token: null
    junction: null
  turns: 0
  length_m: 98.6
