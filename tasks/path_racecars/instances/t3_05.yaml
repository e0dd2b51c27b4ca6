task: path_racecars
id: t3_05
tier: 3
seed: 5400006
reference: {answer: "{\n  \"car_1\": [[1, 8.77, 0], [7.0318, 9.0618, 3.0195], [7.0953, 9.06, 3.0513],\
    \ [7.157, 9.045, 3.0831], [10.8224, 7.8428, 5.0119], [10.8797, 7.8264, 5.0418], [10.939, 7.8216, 5.0716],\
    \ [18.5, 7.8216, 8.8521]],\n  \"car_2\": [[1, 5.66, 0], [18.5, 5.66, 8.75]]\n}", cost: 8.8521, lower_bound: 8.753439,
  bound_method: max over robots of the shortest path among inscribed inflated obstacles (walls and other
    robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.493}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.77]
    goal: [18.5, 7.74, 19.5, 9.24]
    radius: 0.3
  car_2:
    start: [1.0, 5.66]
    goal: [18.5, 4.74, 19.5, 6.24]
    radius: 0.3
obstacles:
  obstacle_1:
  - [6.124, 8.485]
  - [6.097, 7.516]
  - [7.01, 7.19]
  - [7.602, 7.958]
  - [7.055, 8.759]
  obstacle_2:
  - [11.187, 4.916]
  - [9.283, 4.33]
  - [10.743, 2.974]
  obstacle_3:
  - [7.008, 0.581]
  - [8.282, 2.062]
  - [7.477, 2.755]
  - [6.203, 1.274]
  obstacle_4:
  - [11.665, 8.283]
  - [11.383, 9.592]
  - [10.652, 9.434]
  - [10.934, 8.125]
  obstacle_5:
  - [11.998, 2.457]
  - [12.933, 1.395]
  - [13.385, 2.736]
clearance: 0.0
separation: 0.6
