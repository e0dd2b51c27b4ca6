task: path_racecars
id: t3_14
tier: 3
seed: 5400015
reference: {answer: "{\n  \"car_1\": [[1, 7.9, 0], [9.7684, 7.9143, 4.3843], [9.8261, 7.9139, 4.4132],\
    \ [9.8827, 7.9025, 4.4421], [13.2021, 6.9435, 6.1697], [18.5, 4.93, 9.0036]],\n  \"car_2\": [[1, 5.48,\
    \ 0], [1, 5.48, 0.45], [5.6496, 4.6863, 2.8085], [5.7091, 4.6857, 2.8383], [12.6666, 4.6247, 6.3172],\
    \ [12.7257, 4.6322, 6.347], [18.5, 5.96, 9.3095]]\n}", cost: 9.3095, lower_bound: 8.894312, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.304}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.9]
    goal: [18.5, 3.43, 19.5, 4.93]
    radius: 0.3
  car_2:
    start: [1.0, 5.48]
    goal: [18.5, 5.96, 19.5, 7.46]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.234, 5.127]
  - [7.055, 7.131]
  - [5.503, 6.992]
  - [5.682, 4.988]
  obstacle_2:
  - [12.658, 4.928]
  - [13.728, 6.061]
  - [13.094, 6.66]
  - [12.024, 5.527]
  obstacle_3:
  - [5.834, 1.895]
  - [7.392, 1.94]
  - [7.375, 2.54]
  - [5.816, 2.495]
  obstacle_4:
  - [9.795, 7.612]
  - [8.594, 6.247]
  - [10.377, 5.89]
  obstacle_5:
  - [11.896, 1.046]
  - [13.474, 1.31]
  - [13.345, 2.081]
  - [11.767, 1.817]
clearance: 0.0
separation: 0.6
