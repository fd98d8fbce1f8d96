# Route annotations for KITTI sequence 06: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '06'
made_by:
  command: kitti-lang annotate --seq 06 --seed 0
  road_graph: twin 06-f9bd2d577847641e (cache_dir()/twins)
  poses: gt
routes:
- id: 06-s01
  start_frame: 5
  end_frame: 59
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 45
    x: 53.82
    y: 0.77
    token: NR
    junction: 1
  - frame: 59
    x: 70.64
    y: 1.07
    token: null
    junction: null
  turns: 0
  length_m: 64.7
- id: 06-s02
  start_frame: 73
  end_frame: 232
  instruction: Keep going straight and don't take the next two rights.
  encoding:
  - NR
  - NR
  waypoints:
  - frame: 113
    x: 135.27
    y: 0.16
    token: NR
    junction: 3
  - frame: 209
    x: 240.61
    y: 2.04
    token: NR
    junction: 5
  - frame: 232
    x: 257.79
    y: 1.98
    token: null
    junction: null
  turns: 0
  length_m: 170.8
