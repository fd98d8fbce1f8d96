# Route annotations for KITTI sequence 04: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '04'
made_by:
  command: kitti-lang annotate --seq 04 --seed 0
  road_graph: twin 04-3340de247e8ca1e4 (cache_dir()/twins)
  poses: gt
routes:
- id: 04-s01
  start_frame: 130
  end_frame: 175
  instruction: Go straight on, skip the next right.
  encoding:
  - NR
  waypoints:
  - frame: 164
    x: 226.59
    y: -0.06
    token: NR
    junction: 9
  - frame: 175
    x: 243.11
    y: -0.09
    token: null
    junction: null
  turns: 0
  length_m: 65.3
