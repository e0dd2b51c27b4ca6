task: path_racecars
id: t1_18
tier: 1
seed: 5200019
reference: {answer: "{\n  \"car_1\": [[1, 8.77, 0], [6.4862, 6.5605, 2.9573], [18.5, 1.91, 9.3986]]\n}",
  cost: 9.3986, lower_bound: 9.398427, bound_method: max over robots of the shortest path among inscribed
    inflated obstacles (walls and other robots ignored) divided by v_max, proven: false, solver: visibility,
  seconds: 0.047}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 8.77]
    goal: [18.5, 0.41, 19.5, 1.91]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.008, 3.262]
  - [12.073, 2.412]
  - [12.592, 1.259]
  - [13.849, 1.398]
  - [14.106, 2.635]
  obstacle_2:
  - [7.976, 3.688]
  - [6.459, 2.21]
  - [8.498, 1.635]
  obstacle_3:
  - [6.584, 7.679]
  - [6.581, 6.849]
  - [7.369, 6.59]
  - [7.859, 7.259]
  - [7.374, 7.932]
clearance: 0.0
separation: 0.6
