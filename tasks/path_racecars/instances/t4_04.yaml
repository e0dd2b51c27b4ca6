task: path_racecars
id: t4_04
tier: 4
seed: 5500005
reference: {answer: "{\n  \"car_1\": [[1, 2.44, 0], [6.0167, 2.0997, 2.5142], [6.079, 2.0879, 2.546],\
    \ [8.6799, 1.4359, 3.8867], [8.7432, 1.4304, 3.9185], [18.5, 1.4304, 8.7969]],\n  \"car_2\": [[1,\
    \ 8.73, 0], [9.6335, 9.5749, 4.3374], [9.6969, 9.5782, 4.3692], [18.5, 9.02, 8.7796]]\n}", cost: 8.7969,
  lower_bound: 8.759041, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.214}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 2.44]
    goal: [18.5, 0.77, 19.5, 2.27]
    radius: 0.3
  car_2:
    start: [1.0, 8.73]
    goal: [18.5, 7.52, 19.5, 9.02]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.801, 8.395]
  - [9.366, 7.286]
  - [10.595, 7.48]
  - [10.79, 8.71]
  - [9.681, 9.275]
  obstacle_2:
  - [8.027, 3.801]
  - [7.632, 2.509]
  - [8.738, 1.734]
  - [9.818, 2.547]
  - [9.378, 3.825]
  obstacle_3:
  - [7.452, 8.896]
  - [5.829, 7.986]
  - [7.428, 7.035]
  obstacle_4:
  - [12.928, 4.205]
  - [11.77, 2.875]
  - [13.501, 2.538]
  obstacle_5:
  - [11.889, 5.664]
  - [13.456, 5.684]
  - [13.441, 6.862]
  - [11.874, 6.842]
  obstacle_6:
  - [5.992, 1.797]
  - [5.393, 1.232]
  - [5.746, 0.487]
  - [6.562, 0.593]
  - [6.715, 1.402]
clearance: 0.0
separation: 0.6
