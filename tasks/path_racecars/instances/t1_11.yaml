task: path_racecars
id: t1_11
tier: 1
seed: 5200012
reference: {answer: "{\n  \"car_1\": [[1, 5.76, 0], [12.6233, 4.5046, 5.8455], [12.6864, 4.4969, 5.8773],\
    \ [12.7464, 4.4762, 5.9091], [18.5, 2.23, 8.9974]]\n}", cost: 8.9974, lower_bound: 8.926308, bound_method: max
    over robots of the shortest path among inscribed inflated obstacles (walls and other robots ignored)
    divided by v_max, proven: false, solver: visibility, seconds: 0.07}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 5.76]
    goal: [18.5, 0.73, 19.5, 2.23]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.436, 3.584]
  - [12.618, 4.201]
  - [11.779, 3.613]
  - [12.078, 2.634]
  - [13.102, 2.616]
  obstacle_2:
  - [12.412, 7.499]
  - [13.071, 8.898]
  - [12.088, 9.361]
  - [11.429, 7.962]
  obstacle_3:
  - [5.572, 3.376]
  - [7.134, 3.497]
  - [7.08, 4.194]
  - [5.518, 4.073]
clearance: 0.0
separation: 0.6
