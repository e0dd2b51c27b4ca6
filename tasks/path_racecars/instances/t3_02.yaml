task: path_racecars
id: t3_02
tier: 3
seed: 5400003
reference: {answer: "{\n  \"car_1\": [[1, 6.31, 0], [6.4125, 4.5218, 2.8502], [6.4676, 4.5048, 2.8791],\
    \ [13.5203, 2.7112, 6.5177], [13.5831, 2.7025, 6.5494], [18.5, 2.7025, 9.0079]],\n  \"car_2\": [[1,\
    \ 1.33, 0], [1, 1.33, 0.55], [9.9445, 2.6923, 5.0739], [13.5831, 2.7025, 6.8933], [13.6464, 2.7071,\
    \ 6.9251], [13.7074, 2.7247, 6.9569], [18.5, 4.39, 9.4938]]\n}", cost: 9.4938, lower_bound: 8.911397,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.287}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.31]
    goal: [18.5, 2.09, 19.5, 3.59]
    radius: 0.3
  car_2:
    start: [1.0, 1.33]
    goal: [18.5, 4.39, 19.5, 5.89]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.933, 6.877]
  - [10.144, 4.681]
  - [11.94, 5.962]
  obstacle_2:
  - [8.823, 2.03]
  - [8.81, 0.824]
  - [9.952, 0.439]
  - [10.671, 1.407]
  - [9.973, 2.39]
  obstacle_3:
  - [13.832, 4.737]
  - [12.768, 4.547]
  - [12.621, 3.477]
  - [13.593, 3.006]
  - [14.341, 3.784]
  obstacle_4:
  - [6.625, 6.371]
  - [5.218, 5.669]
  - [6.529, 4.802]
  obstacle_5:
  - [13.079, 6.619]
  - [14.948, 7.616]
  - [14.257, 8.911]
  - [12.388, 7.914]
clearance: 0.0
separation: 0.6
