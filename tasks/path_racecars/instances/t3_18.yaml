task: path_racecars
id: t3_18
tier: 3
seed: 5400019
reference: {answer: "{\n  \"car_1\": [[1, 3.77, 0], [8.6636, 7.2706, 4.2127], [8.7211, 7.2857, 4.2425],\
    \ [8.7805, 7.2892, 4.2723], [18.5, 7.77, 9.138]],\n  \"car_2\": [[1, 7.18, 0], [8.7805, 7.2892, 3.8907],\
    \ [18.5, 6.03, 8.7911]]\n}", cost: 9.138, lower_bound: 9.117902, bound_method: max over robots of
    the shortest path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max,
  proven: false, solver: visibility, seconds: 0.184}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.77]
    goal: [18.5, 7.77, 19.5, 9.27]
    radius: 0.3
  car_2:
    start: [1.0, 7.18]
    goal: [18.5, 4.53, 19.5, 6.03]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.24, 4.313]
  - [10.172, 6.342]
  - [8.769, 6.986]
  - [7.837, 4.958]
  obstacle_2:
  - [12.451, 5.695]
  - [12.763, 3.432]
  - [14.567, 4.833]
  obstacle_3:
  - [12.431, 1.302]
  - [11.671, 2.54]
  - [11.12, 2.201]
  - [11.88, 0.963]
  obstacle_4:
  - [13.898, 8.193]
  - [14.829, 8.952]
  - [14.4, 9.479]
  - [13.469, 8.721]
  obstacle_5:
  - [7.354, 3.067]
  - [5.649, 2.145]
  - [7.3, 1.13]
clearance: 0.0
separation: 0.6
