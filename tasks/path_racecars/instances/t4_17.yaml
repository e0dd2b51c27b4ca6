task: path_racecars
id: t4_17
tier: 4
seed: 5500019
reference: {answer: "{\n  \"car_1\": [[1, 1.03, 0], [11.8862, 2.4231, 5.4875], [14.1202, 2.7508, 6.6165],\
    \ [14.1774, 2.7583, 6.6454], [18.5, 2.7583, 8.8067]],\n  \"car_2\": [[1, 4.2, 0], [10.0478, 4.6849,\
    \ 4.5305], [18.5, 5.01, 8.7598]]\n}", cost: 8.8067, lower_bound: 8.794607, bound_method: max over
    robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided
    by v_max, proven: false, solver: visibility, seconds: 0.241}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 1.03]
    goal: [18.5, 2.26, 19.5, 3.76]
    radius: 0.3
  car_2:
    start: [1.0, 4.2]
    goal: [18.5, 5.01, 19.5, 6.51]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.533, 7.775]
  - [12.471, 8.477]
  - [11.474, 7.684]
  - [11.921, 6.492]
  - [13.193, 6.548]
  obstacle_2:
  - [12.187, 3.649]
  - [10.066, 4.382]
  - [9.747, 3.459]
  - [11.868, 2.726]
  obstacle_3:
  - [7.313, 4.034]
  - [6.944, 3.143]
  - [7.678, 2.517]
  - [8.501, 3.021]
  - [8.275, 3.959]
  obstacle_4:
  - [9.532, 6.436]
  - [7.888, 8.045]
  - [7.142, 7.283]
  - [8.787, 5.674]
  obstacle_5:
  - [14.188, 2.455]
  - [12.919, 1.575]
  - [14.315, 0.916]
  obstacle_6:
  - [6.844, 9.058]
  - [5.399, 9.547]
  - [5.698, 8.05]
clearance: 0.0
separation: 0.6
