task: path_racecars
id: t3_07
tier: 3
seed: 5400008
reference: {answer: "{\n  \"car_1\": [[1, 2.99, 0], [18.5, 2.99, 8.75]],\n  \"car_2\": [[1, 7.66, 0],\
    \ [7.6308, 7.3395, 3.3193], [18.5, 5.25, 8.8535]]\n}", cost: 8.8535, lower_bound: 8.847222, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.202}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 2.99]
    goal: [18.5, 1.7, 19.5, 3.2]
    radius: 0.3
  car_2:
    start: [1.0, 7.66]
    goal: [18.5, 3.75, 19.5, 5.25]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.171, 8.641]
  - [10.313, 8.081]
  - [10.582, 7.092]
  - [11.605, 7.041]
  - [11.969, 7.999]
  obstacle_2:
  - [8.383, 2.429]
  - [7.896, 1.176]
  - [8.937, 0.326]
  - [10.068, 1.053]
  - [9.725, 2.353]
  obstacle_3:
  - [6.58, 6.203]
  - [7.064, 4.987]
  - [8.37, 5.071]
  - [8.693, 6.34]
  - [7.587, 7.039]
  obstacle_4:
  - [11.539, 4.78]
  - [11.466, 4.007]
  - [12.179, 3.698]
  - [12.693, 4.281]
  - [12.297, 4.95]
  obstacle_5:
  - [5.545, 9.075]
  - [5.09, 7.83]
  - [6.396, 8.058]
clearance: 0.0
separation: 0.6
