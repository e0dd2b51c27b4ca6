task: path_racecars
id: t1_10
tier: 1
seed: 5200011
reference: {answer: "{\n  \"car_1\": [[1, 6.05, 0], [9.0097, 4.971, 4.0411], [13.2487, 4.5047, 6.1734],\
    \ [13.3081, 4.5089, 6.2032], [18.5, 4.93, 8.8077]]\n}", cost: 8.8077, lower_bound: 8.767115, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.589}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 6.05]
    goal: [18.5, 4.93, 19.5, 6.43]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.788, 5.972]
  - [9.057, 5.271]
  - [9.807, 5.311]
  - [10.001, 6.037]
  - [9.371, 6.445]
  obstacle_2:
  - [14.241, 4.976]
  - [13.885, 7.058]
  - [12.901, 6.89]
  - [13.257, 4.808]
  obstacle_3:
  - [5.801, 3.011]
  - [6.372, 1.421]
  - [7.463, 2.711]
clearance: 0.0
separation: 0.6
