task: shape_formation
id: t7_16
tier: 7
seed: 7700017
reference: {answer: '[{"box": "red_3", "place": [1.0435754615162454, 0.5744504683028473]}, {"box": "red_1",
    "place": [1.0435754615162454, 0.6755495316971527]}, {"box": "blue_6", "place": [0.3344714229482409,
    0.582067346135463]}, {"box": "red_4", "place": [0.9474245384837545, 0.7067908604013832]}, {"box":
    "blue_4", "place": [0.4358610384498401, 0.5965515769214057]}, {"box": "blue_2", "place": [0.3122963854525749,
    0.4804546185883765]}, {"box": "red_2", "place": [0.888, 0.625]}, {"box": "green_1", "place": [0.7569999999999999,
    0.547]}, {"box": "yellow_2", "place": [0.289, 0.336]}, {"box": "yellow_1", "place": [0.13833333333333334,
    0.14933333333333335]}, {"box": "green_5", "place": [0.639, 0.363]}, {"box": "green_6", "place": [0.7729999999999999,
    0.329]}, {"box": "yellow_3", "place": [0.21366666666666667, 0.2426666666666667]}, {"box": "yellow_4",
    "place": [0.063, 0.056]}, {"box": "red_5", "place": [0.9474245384837545, 0.5432091395986168]}, {"box":
    "green_2", "place": [0.8069999999999999, 0.46299999999999997]}, {"box": "blue_1", "place": [0.41137903695517847,
    0.5125716496296611]}, {"box": "green_4", "place": [0.623, 0.581]}, {"box": "green_3", "place": [0.589,
    0.44699999999999995]}, {"box": "blue_3", "place": [0.37291130023871005, 0.41765126032928446]}, {"box":
    "blue_5", "place": [0.24917472310505862, 0.561110076032425]}]', cost: 23.414579, lower_bound: 21.865378,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.8992}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.939, 0.515]
  red_2:
    color: red
    position: [0.219, 0.402]
  red_3:
    color: red
    position: [0.561, 0.066]
  red_4:
    color: red
    position: [0.335, 0.654]
  red_5:
    color: red
    position: [0.461, 0.022]
  blue_1:
    color: blue
    position: [1.017, 0.155]
  blue_2:
    color: blue
    position: [0.431, 0.237]
  blue_3:
    color: blue
    position: [0.709, 0.047]
  blue_4:
    color: blue
    position: [1.0, 0.685]
  blue_5:
    color: blue
    position: [0.31, 0.218]
  blue_6:
    color: blue
    position: [1.128, 0.652]
  green_1:
    color: green
    position: [0.875, 0.543]
  green_2:
    color: green
    position: [1.024, 0.468]
  green_3:
    color: green
    position: [0.486, 0.355]
  green_4:
    color: green
    position: [0.438, 0.351]
  green_5:
    color: green
    position: [0.369, 0.115]
  green_6:
    color: green
    position: [0.791, 0.117]
  yellow_1:
    color: yellow
    position: [0.214, 0.213]
  yellow_2:
    color: yellow
    position: [0.679, 0.75]
  yellow_3:
    color: yellow
    position: [0.816, 0.268]
  yellow_4:
    color: yellow
    position: [0.104, 0.251]
bowls:
  bowl_1:
    center: [0.146, 0.594]
    radius: 0.041
  bowl_2:
    center: [0.242, 0.119]
    radius: 0.048
  bowl_3:
    center: [0.969, 0.25]
    radius: 0.051
  bowl_4:
    center: [0.681, 0.28]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.974, 0.625]
  radius: 0.086
- type: polygon
  color: blue
  vertices:
  - [0.446, 0.598]
  - [0.243, 0.569]
  - [0.369, 0.408]
- type: polygon
  color: green
  vertices:
  - [0.824, 0.53]
  - [0.623, 0.581]
  - [0.572, 0.38]
  - [0.773, 0.329]
- type: line
  color: yellow
  start: [0.063, 0.056]
  end: [0.289, 0.336]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 28.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.804, 1.196]
