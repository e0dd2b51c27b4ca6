task: path_racecars
id: t4_07
tier: 4
seed: 5500008
reference: {answer: "{\n  \"car_1\": [[1, 6.85, 0], [10.2449, 6.9262, 4.6227], [18.5, 6.9262, 8.7503]],\n\
    \  \"car_2\": [[1, 3.53, 0], [8.975, 3.8814, 3.9914], [9.0345, 3.8825, 4.0212], [18.5, 3.8825, 8.754]]\n\
    }", cost: 8.754, lower_bound: 8.753794, bound_method: max over robots of the shortest path among inscribed
    inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.245}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 6.85]
    goal: [18.5, 6.03, 19.5, 7.53]
    radius: 0.3
  car_2:
    start: [1.0, 3.53]
    goal: [18.5, 2.54, 19.5, 4.04]
    radius: 0.3
obstacles:
  obstacle_1:
  - [7.576, 5.49]
  - [6.744, 6.436]
  - [5.587, 5.938]
  - [5.704, 4.683]
  - [6.933, 4.407]
  obstacle_2:
  - [12.138, 9.54]
  - [11.266, 9.071]
  - [11.442, 8.096]
  - [12.423, 7.962]
  - [12.854, 8.854]
  obstacle_3:
  - [12.043, 1.699]
  - [10.855, 2.66]
  - [10.393, 2.088]
  - [11.581, 1.128]
  obstacle_4:
  - [10.233, 6.623]
  - [9.317, 5.438]
  - [10.801, 5.237]
  obstacle_5:
  - [13.084, 6.522]
  - [12.907, 5.674]
  - [13.659, 5.244]
  - [14.301, 5.826]
  - [13.945, 6.616]
  obstacle_6:
  - [6.948, 1.947]
  - [9.293, 2.703]
  - [9.01, 3.58]
  - [6.666, 2.824]
clearance: 0.0
separation: 0.6
