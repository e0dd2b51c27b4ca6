task: path_racecars
id: t1_04
tier: 1
seed: 5200005
reference: {answer: "{\n  \"car_1\": [[1, 3.37, 0], [9.6585, 5.2182, 4.4268], [18.5, 6.12, 8.8705]]\n}",
  cost: 8.8705, lower_bound: 8.870274, bound_method: max over robots of the shortest path among inscribed
    inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.36}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.37]
    goal: [18.5, 6.12, 19.5, 7.62]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.212, 4.324]
  - [9.48, 3.32]
  - [9.715, 4.92]
  obstacle_2:
  - [12.896, 2.205]
  - [14.292, 2.882]
  - [13.976, 3.532]
  - [12.581, 2.854]
  obstacle_3:
  - [14.951, 7.819]
  - [13.98, 8.891]
  - [13.167, 8.155]
  - [14.138, 7.083]
clearance: 0.0
separation: 0.6
