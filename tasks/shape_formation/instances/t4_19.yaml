task: shape_formation
id: t4_19
tier: 4
seed: 7400020
reference: {answer: '[{"box": "red_5", "place": [0.7991, 0.1653]}, {"box": "blue_6", "place": [0.2613,
    0.3978]}, {"box": "blue_2", "place": [0.1681, 0.4759]}, {"box": "blue_3", "place": [0.2819, 0.518]},
    {"box": "red_4", "place": [0.9154, 0.1206]}, {"box": "blue_5", "place": [0.3541, 0.3205]}, {"box":
    "blue_1", "place": [0.396, 0.56]}, {"box": "red_2", "place": [0.8056, 0.2897]}, {"box": "red_1", "place":
    [0.926, 0.322]}, {"box": "red_3", "place": [0.9939, 0.2175]}, {"box": "blue_4", "place": [0.375, 0.4403]}]',
  cost: 13.126721, lower_bound: 10.184406, bound_method: 'each box off its outline moved once (2 handling
    + distance to its outline band / v_max), plus home to the nearest box and the least start-to-outline
    gap per later empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0144}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.882, 0.78]
  red_2:
    color: red
    position: [0.519, 0.725]
  red_3:
    color: red
    position: [1.117, 0.578]
  red_4:
    color: red
    position: [0.342, 0.773]
  red_5:
    color: red
    position: [0.672, 0.195]
  blue_1:
    color: blue
    position: [0.554, 0.647]
  blue_2:
    color: blue
    position: [0.178, 0.65]
  blue_3:
    color: blue
    position: [0.256, 0.58]
  blue_4:
    color: blue
    position: [1.006, 0.566]
  blue_5:
    color: blue
    position: [1.059, 0.188]
  blue_6:
    color: blue
    position: [0.838, 0.266]
bowls:
  bowl_1:
    center: [0.87, 0.183]
    radius: 0.045
  bowl_2:
    center: [0.529, 0.106]
    radius: 0.061
  bowl_3:
    center: [0.657, 0.548]
    radius: 0.063
shapes:
- type: circle
  color: red
  center: [0.888, 0.223]
  radius: 0.106
- type: polygon
  color: blue
  vertices:
  - [0.396, 0.56]
  - [0.168, 0.476]
  - [0.354, 0.32]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
