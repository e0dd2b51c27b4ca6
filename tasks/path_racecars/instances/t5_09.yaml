task: path_racecars
id: t5_09
tier: 5
seed: 5600010
reference: {answer: "{\n  \"car_1\": [[1, 5.96, 0], [1, 5.96, 0.55], [18.5, 5.96, 9.3]],\n  \"car_2\"\
    : [[1, 8.15, 0], [5.2041, 6.2247, 2.312], [5.258, 6.2043, 2.3409], [5.3149, 6.1944, 2.3698], [9.2394,\
    \ 5.7761, 4.3432], [9.302, 5.7657, 4.375], [18.5, 3.9, 9.0677]],\n  \"car_3\": [[1, 2.15, 0], [6.7762,\
    \ 0.7098, 2.9766], [6.8326, 0.6976, 3.0055], [6.8903, 0.6964, 3.0344], [18.5, 0.6964, 8.8393]]\n}",
  cost: 9.3, lower_bound: 9.060358, bound_method: max over robots of the shortest path among inscribed
    inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.401}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 5.96]
    goal: [18.5, 5.88, 19.5, 7.38]
    radius: 0.3
  car_2:
    start: [1.0, 8.15]
    goal: [18.5, 2.4, 19.5, 3.9]
    radius: 0.3
  car_3:
    start: [1.0, 2.15]
    goal: [18.5, 0.25, 19.5, 1.75]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.134, 3.441]
  - [11.329, 1.319]
  - [13.069, 2.548]
  obstacle_2:
  - [13.752, 8.504]
  - [11.306, 8.656]
  - [12.397, 6.462]
  obstacle_3:
  - [9.862, 9.516]
  - [8.569, 8.753]
  - [9.877, 8.014]
  obstacle_4:
  - [7.255, 3.332]
  - [5.041, 2.501]
  - [6.868, 0.999]
  obstacle_5:
  - [8.273, 5.331]
  - [8.116, 4.385]
  - [8.966, 3.944]
  - [9.649, 4.616]
  - [9.221, 5.473]
  obstacle_6:
  - [5.852, 8.807]
  - [5.338, 6.497]
  - [7.597, 7.207]
clearance: 0.0
separation: 0.6
