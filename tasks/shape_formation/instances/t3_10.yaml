task: shape_formation
id: t3_10
tier: 3
seed: 7300011
reference: {answer: '[{"box": "red_5", "place": [0.4425974741155517, 0.5578510841206602]}, {"box": "red_1",
    "place": [0.33520591764980867, 0.5783371191486321]}, {"box": "red_4", "place": [0.3215034787559207,
    0.6868030916914596]}, {"box": "blue_3", "place": [0.7892673512426224, 0.4188637482651449]}, {"box":
    "blue_2", "place": [0.8834697859689514, 0.49679477975654024]}, {"box": "red_2", "place": [0.49526666722224644,
    0.6536559907214803]}, {"box": "blue_5", "place": [0.8342740133221844, 0.30518989574779043]}, {"box":
    "blue_4", "place": [0.9562920949338638, 0.31286662275131794]}, {"box": "blue_1", "place": [0.9866967545323782,
    0.43128495347920653]}, {"box": "red_3", "place": [0.4204264622564724, 0.733352714317768]}]', cost: 11.663381,
  lower_bound: 11.663381, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 987 expansions)
    from the phase+hungarian+2opt plan, seconds: 4.531}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.327, 0.137]
  red_2:
    color: red
    position: [0.839, 0.616]
  red_3:
    color: red
    position: [1.038, 0.485]
  red_4:
    color: red
    position: [0.215, 0.166]
  red_5:
    color: red
    position: [0.404, 0.117]
  blue_1:
    color: blue
    position: [1.165, 0.652]
  blue_2:
    color: blue
    position: [0.892, 0.663]
  blue_3:
    color: blue
    position: [0.196, 0.696]
  blue_4:
    color: blue
    position: [1.064, 0.13]
  blue_5:
    color: blue
    position: [0.575, 0.394]
bowls:
  bowl_1:
    center: [0.564, 0.533]
    radius: 0.062
  bowl_2:
    center: [0.477, 0.273]
    radius: 0.062
  bowl_3:
    center: [0.165, 0.293]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.403, 0.642]
  radius: 0.093
- type: circle
  color: blue
  center: [0.89, 0.393]
  radius: 0.104
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.828, 1.172]
