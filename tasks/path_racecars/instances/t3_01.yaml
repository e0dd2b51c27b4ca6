task: path_racecars
id: t3_01
tier: 3
seed: 5400002
reference: {answer: "{\n  \"car_1\": [[1, 8, 0], [6.3549, 8.8162, 2.7084], [18.5, 8.22, 8.7883]],\n  \"\
    car_2\": [[1, 1.97, 0], [5.4214, 1.6104, 2.2181], [5.4791, 1.608, 2.247], [13.5437, 2.5241, 6.3053],\
    \ [13.603, 2.5284, 6.3351], [18.5, 2.5284, 8.7836]]\n}", cost: 8.7883, lower_bound: 8.787874, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.241}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.0]
    goal: [18.5, 6.72, 19.5, 8.22]
    radius: 0.3
  car_2:
    start: [1.0, 1.97]
    goal: [18.5, 1.2, 19.5, 2.7]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.681, 3.67]
  - [13.395, 5.682]
  - [12.661, 5.578]
  - [12.948, 3.566]
  obstacle_2:
  - [8.255, 6.274]
  - [8.386, 5.125]
  - [9.52, 4.894]
  - [10.089, 5.901]
  - [9.308, 6.754]
  obstacle_3:
  - [13.885, 0.592]
  - [14.444, 1.847]
  - [13.595, 2.225]
  - [13.035, 0.97]
  obstacle_4:
  - [5.39, 8.012]
  - [5.562, 6.925]
  - [6.651, 6.753]
  - [7.15, 7.734]
  - [6.371, 8.513]
  obstacle_5:
  - [5.631, 3.776]
  - [5.463, 1.911]
  - [7.162, 2.698]
clearance: 0.0
separation: 0.6
