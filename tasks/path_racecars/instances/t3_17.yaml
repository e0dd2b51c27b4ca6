task: path_racecars
id: t3_17
tier: 3
seed: 5400018
reference: {answer: "{\n  \"car_1\": [[1, 8.94, 0], [13.384, 8.0484, 6.2081], [13.4469, 8.0393, 6.2399],\
    \ [18.5, 7.3, 8.7934]],\n  \"car_2\": [[1, 2.68, 0], [8.9113, 2.4416, 3.9575], [13.5896, 1.9468, 6.3097],\
    \ [13.6528, 1.9403, 6.3415], [18.5, 1.9403, 8.7651]]\n}", cost: 8.7934, lower_bound: 8.79312, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.182}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.94]
    goal: [18.5, 5.8, 19.5, 7.3]
    radius: 0.3
  car_2:
    start: [1.0, 2.68]
    goal: [18.5, 0.87, 19.5, 2.37]
    radius: 0.3
obstacles:
  obstacle_1:
  - [5.734, 7.508]
  - [5.506, 5.936]
  - [6.981, 6.524]
  obstacle_2:
  - [13.77, 3.391]
  - [13.294, 2.86]
  - [13.652, 2.244]
  - [14.349, 2.394]
  - [14.421, 3.103]
  obstacle_3:
  - [8.878, 2.14]
  - [9.21, 0.68]
  - [10.309, 1.697]
  obstacle_4:
  - [14.133, 6.829]
  - [13.372, 7.745]
  - [12.266, 7.304]
  - [12.343, 6.116]
  - [13.497, 5.822]
  obstacle_5:
  - [8.839, 3.61]
  - [10.809, 3.699]
  - [10.766, 4.657]
  - [8.796, 4.568]
clearance: 0.0
separation: 0.6
