# Route annotations for KITTI sequence 13: made by `kitti-lang annotate`, then reviewed.
# Frames index the KITTI sequence; x, y are world coordinates (velodyne frame of frame 0).
schema: kitti-lang/annotations-1
seq: '13'
made_by:
  command: kitti-lang annotate --seq 13 --seed 0
  road_graph: /root/.cache/kitti-lang/twins/13-94533adfc82765f8
  poses: semantickitti
  note: 'trajectory from SemanticKITTI''s SuMa poses (a SLAM estimate, NOT ground truth: KITTI publishes no ground truth for
    11-21)'
routes:
- id: 13-r01
  start_frame: 0
  end_frame: 899
  instruction: Go down this road and turn right at the second opportunity, after that take the fourth right, and you're there.
  encoding:
  - NR
  - R
  - NR
  - NR
  - NR
  - R
  waypoints:
  - frame: 109
    x: 111.68
    y: 5.04
    token: NR
    junction: 17
  - frame: 173
    x: 141.74
    y: -1.1
    token: R
    junction: 1
  - frame: 405
    x: 127.05
    y: -152.26
    token: NR
    junction: 21
  - frame: 656
    x: 10.87
    y: -184.1
    token: NR
    junction: 56
  - frame: 683
    x: -19.8
    y: -164.25
    token: NR
    junction: 9
  - frame: 867
    x: -15.75
    y: -126.93
    token: R
    junction: 3
  - frame: 899
    x: -14.16
    y: -148.69
    token: null
    junction: null
  turns: 2
  length_m: 710.9
- id: 13-r02
  start_frame: 1178
  end_frame: 2171
  instruction: Please turn left at the second set of lights and then skip the first right and take the next one.
  encoding:
  - TNL
  - TL
  - NR
  - R
  waypoints:
  - frame: 1919
    x: -37.7
    y: -119.44
    token: TNL
    junction: 60
  - frame: 1990
    x: -12.28
    y: -104.43
    token: TL
    junction: 3
  - frame: 2038
    x: -15.42
    y: -68.14
    token: NR
    junction: 35
  - frame: 2137
    x: -8.04
    y: -0.03
    token: R
    junction: 6
  - frame: 2171
    x: 14.25
    y: 0.62
    token: null
    junction: null
  turns: 2
  length_m: 835.9
- id: 13-r03
  start_frame: 2380
  end_frame: 3204
  instruction: Please turn left at the second opportunity, then turn left at the next junction, then turn left at the third
    opportunity, and you're there.
  encoding:
  - NL
  - L
  - L
  - NL
  - NL
  - L
  waypoints:
  - frame: 2603
    x: 169.39
    y: 220.11
    token: NL
    junction: 41
  - frame: 2700
    x: 155.57
    y: 280.09
    token: L
    junction: 7
  - frame: 2906
    x: -30.15
    y: 260.64
    token: L
    junction: 8
  - frame: 2966
    x: -26.31
    y: 196.67
    token: NL
    junction: 47
  - frame: 3054
    x: -24.31
    y: 110.23
    token: NL
    junction: 50
  - frame: 3176
    x: -7.88
    y: 0.16
    token: L
    junction: 6
  - frame: 3204
    x: 14.24
    y: 0.79
    token: null
    junction: null
  turns: 3
  length_m: 753.6
