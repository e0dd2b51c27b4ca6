task: path_racecars
id: t4_19
tier: 4
seed: 5500021
reference: {answer: "{\n  \"car_1\": [[1, 3.53, 0], [8.9118, 4.4243, 3.9811], [8.9742, 4.4358, 4.0129],\
    \ [18.5, 6.46, 8.8822]],\n  \"car_2\": [[1, 1.15, 0], [5.3421, 2.5688, 2.2841], [5.3993, 2.5763, 2.313],\
    \ [9.4073, 3.0865, 4.3332], [12.5921, 2.9646, 5.9268], [12.6507, 2.9543, 5.9566], [18.5, 1.89, 8.9293]]\n\
    }", cost: 8.9293, lower_bound: 8.881878, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.279}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 3.53]
    goal: [18.5, 6.46, 19.5, 7.96]
    radius: 0.3
  car_2:
    start: [1.0, 1.15]
    goal: [18.5, 0.39, 19.5, 1.89]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.978, 0.93]
  - [13.174, 1.957]
  - [12.569, 2.662]
  - [11.373, 1.635]
  obstacle_2:
  - [11.981, 6.286]
  - [13.684, 7.777]
  - [13.084, 8.463]
  - [11.381, 6.972]
  obstacle_3:
  - [10.135, 2.292]
  - [9.416, 2.783]
  - [8.727, 2.252]
  - [9.02, 1.432]
  - [9.89, 1.457]
  obstacle_4:
  - [8.4, 8.526]
  - [6.597, 9.145]
  - [6.962, 7.274]
  obstacle_5:
  - [8.938, 6.618]
  - [7.817, 6.286]
  - [7.786, 5.117]
  - [8.888, 4.727]
  - [9.6, 5.654]
  obstacle_6:
  - [7.04, 1.686]
  - [5.41, 2.273]
  - [5.717, 0.568]
clearance: 0.0
separation: 0.6
