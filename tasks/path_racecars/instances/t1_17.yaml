task: path_racecars
id: t1_17
tier: 1
seed: 5200018
reference: {answer: "{\n  \"car_1\": [[1, 7.63, 0], [13.0804, 5.4432, 6.1384], [13.1387, 5.4321, 6.1681],\
    \ [13.1938, 5.4098, 6.1979], [18.5, 2.43, 9.2408]]\n}", cost: 9.2408, lower_bound: 9.133118, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.047}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 7.63]
    goal: [18.5, 0.93, 19.5, 2.43]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.134, 3.366]
  - [13.55, 4.546]
  - [13.053, 5.141]
  - [11.637, 3.962]
  obstacle_2:
  - [8.792, 5.316]
  - [8.384, 3.758]
  - [9.936, 4.184]
  obstacle_3:
  - [12.038, 7.404]
  - [12.371, 6.739]
  - [13.106, 6.85]
  - [13.227, 7.584]
  - [12.567, 7.926]
clearance: 0.0
separation: 0.6
