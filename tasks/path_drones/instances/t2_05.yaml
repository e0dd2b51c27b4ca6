task: path_drones
id: t2_05
tier: 2
seed: 5400006
reference: {answer: "{\n  \"drone_1\": [[0.74, 1.8, 0], [5.1969, 3.8961, 2.4626], [6.62, 4.62, 3.261]],\n\
    \  \"drone_2\": [[2.8, 4.92, 0], [4.8031, 3.8961, 1.1249], [4.8506, 3.8816, 1.1498], [4.9, 3.8768,\
    \ 1.1747], [5.1, 3.8768, 1.2747], [5.1494, 3.8816, 1.2996], [8.51, 4.4, 2.9998]],\n  \"drone_3\":\
    \ [[2.5, 2.35, 0], [4.8031, 3.4239, 1.2706], [4.8506, 3.4384, 1.2955], [4.9, 3.4432, 1.3204], [8.17,\
    \ 3.4432, 2.9554]]\n}", cost: 3.261, lower_bound: 3.260871, bound_method: max over robots of the shortest
    path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.06}
workspace: [0.0, 0.0, 10.0, 6.0]
v_max: 2.0
t_max: 8.0
robots:
  drone_1:
    start: [0.74, 1.8]
    goal: [6.62, 4.62, 7.22, 5.22]
    radius: 0.15
  drone_2:
    start: [2.8, 4.92]
    goal: [8.51, 4.4, 9.11, 5.0]
    radius: 0.15
  drone_3:
    start: [2.5, 2.35]
    goal: [8.17, 2.95, 8.77, 3.55]
    radius: 0.15
obstacles:
  wall_lower:
  - [4.9, 0.0]
  - [5.1, 0.0]
  - [5.1, 3.19]
  - [4.9, 3.19]
  wall_upper:
  - [4.9, 4.13]
  - [5.1, 4.13]
  - [5.1, 6.0]
  - [4.9, 6.0]
clearance: 0.1
separation: 0.5
