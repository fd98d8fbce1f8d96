# Route annotations for KITTI sequence 00: made by `kitti-lang annotate`, then reviewed.
# 00-r03 was shortened by hand (2026-12-22) to end 25 m after junction 53: its old tail passed junction 55,
# where the road bears left 33 deg beside a right branch; the KITTI-like twin's graph labels that passage a left
# turn and the clean one straight on, so no token could name it in both (annotate --check, every profile).
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '00'
made_by:
  command: kitti-lang annotate --seq 00 --seed 0
  road_graph: twin 00-a33c12a74b7c0b1a (cache_dir()/twins)
  poses: gt
  check: kitti_lang.replay.drivable.check_route
  dropped: []
routes:
- id: 00-r01
  start_frame: 27
  end_frame: 257
  instruction: Go down this road and take a right at the next intersection, after that take the first left, and you're there.
  encoding:
  - R
  - L
  waypoints:
  - frame: 127
    x: 89.75
    y: -3.24
    token: R
    junction: 1
  - frame: 227
    x: 101.18
    y: -59.14
    token: L
    junction: 2
  - frame: 257
    x: 123.1
    y: -64.37
    token: null
    junction: null
  turns: 2
  length_m: 157.4
- id: 00-r02
  start_frame: 258
  end_frame: 628
  instruction: Go down this road and hang a left at the first opportunity, after that turn right at the second opportunity.
  encoding:
  - L
  - NR
  - R
  waypoints:
  - frame: 445
    x: 245.17
    y: -56.24
    token: L
    junction: 3
  - frame: 491
    x: 243.25
    y: -18.36
    token: NR
    junction: 41
  - frame: 603
    x: 253.44
    y: 14.31
    token: R
    junction: 4
  - frame: 628
    x: 275.18
    y: 15.06
    token: null
    junction: null
  turns: 2
  length_m: 232.6
- id: 00-r03
  start_frame: 1514
  end_frame: 1723
  instruction: Turn left at the next junction, then go past the next two lefts. That's it.
  encoding:
  - L
  - NL
  - NL
  waypoints:
  - frame: 1574
    x: 91.14
    y: -3.55
    token: L
    junction: 1
  - frame: 1650
    x: 85.51
    y: -65.57
    token: NL
    junction: 2
  - frame: 1693
    x: 65.05
    y: -100.55
    token: NL
    junction: 53
  - frame: 1723
    x: 51.54
    y: -117.34
    token: null
    junction: null
  turns: 1
  length_m: 170.4
- id: 00-r04
  start_frame: 3451
  end_frame: 4004
  instruction: Okay, go right at the lights, then turn left at the second opportunity, then take the third left
  encoding:
  - TR
  - NL
  - L
  - NL
  - NL
  - L
  waypoints:
  - frame: 3562
    x: 253.79
    y: 14.61
    token: TR
    junction: 4
  - frame: 3607
    x: 304.41
    y: 16.55
    token: NL
    junction: 51
  - frame: 3700
    x: 376.14
    y: 32.44
    token: L
    junction: 5
  - frame: 3747
    x: 372.5
    y: 78.95
    token: NL
    junction: 44
  - frame: 3859
    x: 366.4
    y: 197.69
    token: NL
    junction: 6
  - frame: 3983
    x: 359.33
    y: 268.9
    token: L
    junction: 18
  - frame: 4004
    x: 337.51
    y: 270.8
    token: null
    junction: null
  turns: 3
  length_m: 476.8
- id: 00-r05
  start_frame: 4005
  end_frame: 4442
  instruction: Please take a left at the next intersection.
  encoding:
  - L
  waypoints:
  - frame: 4388
    x: -14.38
    y: 19.78
    token: L
    junction: 19
  - frame: 4442
    x: -2.0
    y: 2.14
    token: null
    junction: null
  turns: 1
  length_m: 480.7
