task: path_racecars
id: t3_04
tier: 3
seed: 5400005
reference: {answer: "{\n  \"car_1\": [[1, 8.31, 0], [12.0294, 7.6265, 5.5253], [13.9684, 7.6225, 6.4949],\
    \ [18.5, 7.6225, 8.7607]],\n  \"car_2\": [[1, 5.66, 0], [10.6359, 6.5417, 4.8381], [18.5, 5.96, 8.7809]]\n\
    }", cost: 8.7809, lower_bound: 8.763407, bound_method: max over robots of the shortest path among
    inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.232}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.31]
    goal: [18.5, 7.19, 19.5, 8.69]
    radius: 0.3
  car_2:
    start: [1.0, 5.66]
    goal: [18.5, 4.46, 19.5, 5.96]
    radius: 0.3
obstacles:
  obstacle_1:
  - [9.18, 1.425]
  - [11.286, 1.82]
  - [11.076, 2.936]
  - [8.97, 2.541]
  obstacle_2:
  - [6.299, 4.433]
  - [8.365, 5.158]
  - [8.092, 5.936]
  - [6.026, 5.21]
  obstacle_3:
  - [13.949, 3.54]
  - [12.951, 4.434]
  - [12.362, 3.776]
  - [13.361, 2.882]
  obstacle_4:
  - [13.003, 9.608]
  - [12.03, 7.93]
  - [13.969, 7.926]
  obstacle_5:
  - [10.025, 5.805]
  - [10.249, 5.093]
  - [10.995, 5.086]
  - [11.233, 5.793]
  - [10.633, 6.238]
clearance: 0.0
separation: 0.6
