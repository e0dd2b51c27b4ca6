task: path_racecars
id: t1_01
tier: 1
seed: 5200002
reference: {answer: "{\n  \"car_1\": [[1, 6.32, 0], [18.5, 1.82, 9.0347]]\n}", cost: 9.0347, lower_bound: 9.034655,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.359}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.32]
    goal: [18.5, 0.32, 19.5, 1.82]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.52, 6.513]
  - [6.194, 7.167]
  - [5.898, 6.567]
  - [7.224, 5.913]
  obstacle_2:
  - [13.258, 4.345]
  - [14.537, 5.13]
  - [14.216, 5.653]
  - [12.937, 4.868]
  obstacle_3:
  - [8.686, 2.175]
  - [8.168, 3.911]
  - [7.253, 3.638]
  - [7.771, 1.902]
clearance: 0.0
separation: 0.6
