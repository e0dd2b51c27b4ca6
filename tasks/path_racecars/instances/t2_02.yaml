task: path_racecars
id: t2_02
tier: 2
seed: 5300003
reference: {answer: "{\n  \"car_1\": [[1, 5.27, 0], [7.3376, 4.5224, 3.1908], [7.3981, 4.503, 3.2226],\
    \ [10.9502, 3.3352, 5.0922], [18.5, 1.84, 8.9405]]\n}", cost: 8.9405, lower_bound: 8.93064, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.101}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 5.27]
    goal: [18.5, 0.34, 19.5, 1.84]
    radius: 0.3
obstacles:
  obstacle_1:
  - [6.492, 4.054]
  - [6.413, 3.257]
  - [7.146, 2.934]
  - [7.68, 3.533]
  - [7.276, 4.225]
  obstacle_2:
  - [7.742, 7.936]
  - [7.248, 6.69]
  - [8.574, 6.885]
  obstacle_3:
  - [11.926, 3.944]
  - [11.349, 5.595]
  - [10.449, 5.28]
  - [11.026, 3.629]
  obstacle_4:
  - [13.871, 9.113]
  - [11.559, 9.415]
  - [11.346, 7.782]
  - [13.657, 7.479]
  obstacle_5:
  - [13.379, 4.999]
  - [13.551, 4.259]
  - [14.308, 4.193]
  - [14.604, 4.893]
  - [14.03, 5.391]
clearance: 0.0
separation: 0.6
