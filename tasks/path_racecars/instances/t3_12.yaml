task: path_racecars
id: t3_12
tier: 3
seed: 5400013
reference: {answer: "{\n  \"car_1\": [[1, 2.49, 0], [8.6741, 5.8312, 4.185], [8.732, 5.8448, 4.2148],\
    \ [8.7914, 5.8468, 4.2446], [12.49, 5.8916, 6.0941], [12.5475, 5.8956, 6.123], [12.6033, 5.9104, 6.1519],\
    \ [18.5, 8.09, 9.2953]],\n  \"car_2\": [[1, 8.99, 0], [1, 8.99, 0.45], [7.0648, 7.6894, 3.5514], [18.5,\
    \ 3.17, 9.6994]]\n}", cost: 9.6994, lower_bound: 9.248989, bound_method: max over robots of the shortest
    path among inscribed inflated obstacles (walls and other robots ignored) divided by v_max, proven: false,
  solver: visibility, seconds: 0.202}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 2.49]
    goal: [18.5, 8.09, 19.5, 9.59]
    radius: 0.3
  car_2:
    start: [1.0, 8.99]
    goal: [18.5, 1.67, 19.5, 3.17]
    radius: 0.3
obstacles:
  obstacle_1:
  - [10.826, 1.846]
  - [12.699, 1.9]
  - [12.663, 3.176]
  - [10.789, 3.122]
  obstacle_2:
  - [12.657, 8.341]
  - [10.719, 7.406]
  - [12.498, 6.195]
  obstacle_3:
  - [6.896, 3.404]
  - [5.188, 2.737]
  - [6.619, 1.592]
  obstacle_4:
  - [6.983, 7.397]
  - [6.107, 7.268]
  - [5.958, 6.396]
  - [6.742, 5.985]
  - [7.376, 6.604]
  obstacle_5:
  - [8.399, 3.817]
  - [9.466, 4.755]
  - [8.772, 5.544]
  - [7.705, 4.606]
clearance: 0.0
separation: 0.6
