task: path_racecars
id: t1_15
tier: 1
seed: 5200016
reference: {answer: "{\n  \"car_1\": [[1, 6.45, 0], [13.6829, 4.729, 6.3996], [13.742, 4.7216, 6.4294],\
    \ [18.5, 4.7216, 8.8084]]\n}", cost: 8.8084, lower_bound: 8.807883, bound_method: max over robots
    of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by
    v_max, proven: false, solver: visibility, seconds: 0.048}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.45]
    goal: [18.5, 3.81, 19.5, 5.31]
    radius: 0.3
obstacles:
  obstacle_1:
  - [14.449, 5.466]
  - [13.475, 7.012]
  - [12.776, 6.571]
  - [13.75, 5.025]
  obstacle_2:
  - [12.436, 2.771]
  - [12.276, 1.707]
  - [13.238, 1.226]
  - [13.993, 1.992]
  - [13.497, 2.947]
  obstacle_3:
  - [10.018, 2.689]
  - [8.752, 2.717]
  - [8.334, 1.522]
  - [9.342, 0.756]
  - [10.382, 1.477]
clearance: 0.0
separation: 0.6
