task: path_racecars
id: t2_01
tier: 2
seed: 5300002
reference: {answer: "{\n  \"car_1\": [[1, 7.71, 0], [7.6304, 5.9111, 3.4351], [7.6937, 5.9065, 3.4669],\
    \ [8.8197, 5.9425, 4.0302], [11.9363, 6.0672, 5.5898], [18.5, 6.05, 8.8717]]\n}", cost: 8.8717, lower_bound: 8.869365,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.098}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.71]
    goal: [18.5, 4.55, 19.5, 6.05]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.289, 4.318]
  - [6.952, 4.15]
  - [7.766, 3.077]
  obstacle_2:
  - [11.924, 5.764]
  - [10.944, 4.903]
  - [12.18, 4.484]
  obstacle_3:
  - [14.469, 3.879]
  - [14.656, 5.085]
  - [14.189, 5.158]
  - [14.002, 3.951]
  obstacle_4:
  - [8.192, 7.96]
  - [7.302, 7.27]
  - [7.684, 6.21]
  - [8.81, 6.246]
  - [9.124, 7.328]
  obstacle_5:
  - [12.672, 9.251]
  - [11.069, 7.753]
  - [13.167, 7.114]
clearance: 0.0
separation: 0.6
