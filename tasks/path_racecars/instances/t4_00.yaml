task: path_racecars
id: t4_00
tier: 4
seed: 5500001
reference: {answer: "{\n  \"car_1\": [[1, 5.36, 0], [10.8453, 4.1773, 4.9581], [10.9043, 4.1692, 4.9879],\
    \ [14.0125, 3.596, 6.5683], [14.076, 3.596, 6.6001], [18.5, 3.92, 8.8181]],\n  \"car_2\": [[1, 7.79,\
    \ 0], [11.4141, 6.8855, 5.2267], [12.7871, 6.8405, 5.9136], [18.5, 6.8405, 8.7701]]\n}", cost: 8.8181,
  lower_bound: 8.760217, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.242}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.5
robots:
  car_1:
    start: [1.0, 5.36]
    goal: [18.5, 3.92, 19.5, 5.42]
    radius: 0.3
  car_2:
    start: [1.0, 7.79]
    goal: [18.5, 6.35, 19.5, 7.85]
    radius: 0.3
obstacles:
  obstacle_1:
  - [5.783, 4.08]
  - [5.471, 2.707]
  - [6.68, 1.985]
  - [7.74, 2.913]
  - [7.186, 4.207]
  obstacle_2:
  - [14.448, 5.809]
  - [13.248, 5.682]
  - [12.998, 4.501]
  - [14.044, 3.898]
  - [14.94, 4.707]
  obstacle_3:
  - [10.037, 2.003]
  - [11.398, 3.266]
  - [10.834, 3.874]
  - [9.473, 2.61]
  obstacle_4:
  - [8.055, 6.298]
  - [5.9, 6.653]
  - [5.751, 5.75]
  - [7.906, 5.395]
  obstacle_5:
  - [12.179, 9.279]
  - [11.043, 8.508]
  - [11.424, 7.189]
  - [12.797, 7.144]
  - [13.263, 8.436]
  obstacle_6:
  - [9.82, 9.585]
  - [7.915, 8.706]
  - [9.628, 7.496]
clearance: 0.0
separation: 0.6
