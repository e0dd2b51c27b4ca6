task: path_racecars
id: t4_05
tier: 4
seed: 5500006
reference: {answer: "{\n  \"car_1\": [[1, 3.26, 0], [1, 3.26, 0.25], [9.5656, 5.1963, 4.6409], [9.6278,\
    \ 5.2092, 4.6727], [9.6912, 5.2088, 4.7045], [13.3926, 5.0516, 6.5569], [13.4517, 5.0587, 6.5867],\
    \ [18.5, 5.8, 9.138]],\n  \"car_2\": [[1, 5.04, 0], [9.6278, 5.2092, 4.3148], [9.6912, 5.2088, 4.3466],\
    \ [9.7533, 5.1953, 4.3784], [18.5, 2.54, 8.9489]]\n}", cost: 9.138, lower_bound: 8.912072, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.446}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 3.26]
    goal: [18.5, 5.8, 19.5, 7.3]
    radius: 0.3
  car_2:
    start: [1.0, 5.04]
    goal: [18.5, 1.04, 19.5, 2.54]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.543, 8.158]
  - [12.368, 8.23]
  - [12.342, 8.885]
  - [10.517, 8.813]
  obstacle_2:
  - [8.506, 4.539]
  - [8.5, 3.33]
  - [9.649, 2.951]
  - [10.364, 3.925]
  - [9.658, 4.907]
  obstacle_3:
  - [13.115, 3.073]
  - [12.908, 1.672]
  - [14.225, 2.194]
  obstacle_4:
  - [9.036, 7.038]
  - [6.936, 7.865]
  - [7.27, 5.633]
  obstacle_5:
  - [7.006, 2.297]
  - [7.477, 0.605]
  - [8.707, 1.859]
  obstacle_6:
  - [13.386, 5.355]
  - [14.97, 6.052]
  - [14.597, 6.899]
  - [13.013, 6.202]
clearance: 0.0
separation: 0.6
