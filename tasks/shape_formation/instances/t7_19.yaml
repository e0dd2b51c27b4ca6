task: shape_formation
id: t7_19
tier: 7
seed: 7700020
reference: {answer: '[{"box": "yellow_4", "place": [0.73, 0.147]}, {"box": "blue_6", "place": [0.6236104539816014,
    0.5689237029014711]}, {"box": "yellow_3", "place": [0.9913333333333334, 0.09233333333333332]}, {"box":
    "blue_3", "place": [0.5343185431596884, 0.5214387398195158]}, {"box": "green_4", "place": [0.7414,
    0.3408666666666667]}, {"box": "red_2", "place": [0.40219270301587423, 0.3269692713064758]}, {"box":
    "red_3", "place": [0.28956062768201635, 0.3340554808481935]}, {"box": "red_4", "place": [0.24801601653165142,
    0.22912577083217398]}, {"box": "blue_2", "place": [0.5315727244717596, 0.7397887993124976]}, {"box":
    "yellow_2", "place": [0.8606666666666667, 0.11966666666666666]}, {"box": "blue_4", "place": [0.7217628345563579,
    0.6341925448065121]}, {"box": "green_6", "place": [0.8115333333333332, 0.4825999999999999]}, {"box":
    "green_5", "place": [0.8785999999999999, 0.42513333333333336]}, {"box": "yellow_1", "place": [1.122,
    0.065]}, {"box": "green_1", "place": [0.8084666666666667, 0.2834]}, {"box": "blue_5", "place": [0.6372999691893562,
    0.6876767924374737]}, {"box": "green_2", "place": [0.8958, 0.34540000000000004]}, {"box": "red_1",
    "place": [0.43025854264527214, 0.21766004294227084]}, {"box": "red_5", "place": [0.33497211012518585,
    0.15718943407088593]}, {"box": "blue_1", "place": [0.5273087836019577, 0.639102560967139]}, {"box":
    "green_3", "place": [0.7241999999999998, 0.4206]}]', cost: 22.97513, lower_bound: 21.835667, bound_method: 'the
    larger of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 2.1526}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.964, 0.34]
  red_2:
    color: red
    position: [0.659, 0.334]
  red_3:
    color: red
    position: [0.177, 0.474]
  red_4:
    color: red
    position: [0.061, 0.387]
  red_5:
    color: red
    position: [0.149, 0.04]
  blue_1:
    color: blue
    position: [0.377, 0.08]
  blue_2:
    color: blue
    position: [0.122, 0.294]
  blue_3:
    color: blue
    position: [0.728, 0.046]
  blue_4:
    color: blue
    position: [1.116, 0.104]
  blue_5:
    color: blue
    position: [0.858, 0.296]
  blue_6:
    color: blue
    position: [0.81, 0.175]
  green_1:
    color: green
    position: [1.063, 0.071]
  green_2:
    color: green
    position: [1.172, 0.757]
  green_3:
    color: green
    position: [0.358, 0.528]
  green_4:
    color: green
    position: [0.407, 0.295]
  green_5:
    color: green
    position: [0.97, 0.499]
  green_6:
    color: green
    position: [0.768, 0.666]
  yellow_1:
    color: yellow
    position: [1.038, 0.308]
  yellow_2:
    color: yellow
    position: [0.197, 0.632]
  yellow_3:
    color: yellow
    position: [0.584, 0.726]
  yellow_4:
    color: yellow
    position: [0.626, 0.101]
bowls:
  bowl_1:
    center: [0.216, 0.304]
    radius: 0.05
  bowl_2:
    center: [0.136, 0.73]
    radius: 0.064
  bowl_3:
    center: [0.514, 0.405]
    radius: 0.051
  bowl_4:
    center: [0.963, 0.207]
    radius: 0.042
shapes:
- type: circle
  color: red
  center: [0.341, 0.253]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.521, 0.745]
  - [0.535, 0.51]
  - [0.732, 0.641]
- type: polygon
  color: green
  vertices:
  - [0.698, 0.402]
  - [0.791, 0.271]
  - [0.922, 0.364]
  - [0.829, 0.495]
- type: line
  color: yellow
  start: [1.122, 0.065]
  end: [0.73, 0.147]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 27.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.813, 1.187]
