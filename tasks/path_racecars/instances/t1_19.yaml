task: path_racecars
id: t1_19
tier: 1
seed: 5200020
reference: {answer: "{\n  \"car_1\": [[1, 5.53, 0], [11.7682, 4.8344, 5.3954], [11.8258, 4.8302, 5.4243],\
    \ [13.2578, 4.5872, 6.1506], [18.5, 3.54, 8.8235]]\n}", cost: 8.8235, lower_bound: 8.807546, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.043}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 5.53]
    goal: [18.5, 2.04, 19.5, 3.54]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.775, 4.531]
  - [12.28, 3.17]
  - [13.207, 4.288]
  obstacle_2:
  - [10.307, 7.05]
  - [9.383, 7.891]
  - [8.298, 7.272]
  - [8.552, 6.049]
  - [9.793, 5.912]
  obstacle_3:
  - [7.776, 4.598]
  - [6.377, 4.114]
  - [7.496, 3.144]
clearance: 0.0
separation: 0.6
