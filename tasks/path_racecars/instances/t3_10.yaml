task: path_racecars
id: t3_10
tier: 3
seed: 5400011
reference: {answer: "{\n  \"car_1\": [[1, 3.87, 0], [1, 3.87, 0.5], [18.5, 7.23, 9.4099]],\n  \"car_2\"\
    : [[1, 2.23, 0], [7.6104, 4.8096, 3.548], [7.6728, 4.8209, 3.5798], [18.5, 5.23, 8.9973]]\n}", cost: 9.4099,
  lower_bound: 8.939785, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.226}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 3.87]
    goal: [18.5, 7.23, 19.5, 8.73]
    radius: 0.3
  car_2:
    start: [1.0, 2.23]
    goal: [18.5, 5.23, 19.5, 6.73]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.412, 3.856]
  - [10.756, 3.61]
  - [11.797, 2.299]
  obstacle_2:
  - [7.695, 4.518]
  - [6.685, 3.977]
  - [6.889, 2.849]
  - [8.024, 2.694]
  - [8.522, 3.726]
  obstacle_3:
  - [5.425, 7.081]
  - [5.92, 6.219]
  - [6.892, 6.422]
  - [6.999, 7.411]
  - [6.092, 7.818]
  obstacle_4:
  - [10.427, 8.081]
  - [9.66, 6.07]
  - [11.786, 6.412]
  obstacle_5:
  - [11.988, 8.652]
  - [13.883, 7.212]
  - [14.182, 9.573]
clearance: 0.0
separation: 0.6
