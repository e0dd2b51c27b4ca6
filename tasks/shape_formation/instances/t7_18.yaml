task: shape_formation
id: t7_18
tier: 7
seed: 7700019
reference: {answer: '[{"box": "yellow_4", "place": [0.272, 0.4816666666666667]}, {"box": "red_4", "place":
    [0.47934885324236176, 0.6598224055585444]}, {"box": "green_2", "place": [1.0562666666666667, 0.6687333333333333]},
    {"box": "blue_1", "place": [1.1387366924571605, 0.12932193083059973]}, {"box": "green_4", "place":
    [1.0910666666666666, 0.49406666666666654]}, {"box": "yellow_3", "place": [0.292, 0.5803333333333334]},
    {"box": "red_2", "place": [0.43677558845189024, 0.4940104867048186]}, {"box": "green_1", "place":
    [0.9917333333333334, 0.4992666666666667]}, {"box": "blue_2", "place": [1.0141964502937082, 0.3144435432066589]},
    {"box": "yellow_2", "place": [0.312, 0.679]}, {"box": "green_5", "place": [0.9569333333333333, 0.6739333333333334]},
    {"box": "blue_4", "place": [1.0762436964270758, 0.2323103882881789]}, {"box": "blue_6", "place": [0.9161913158111441,
    0.11425293186330175]}, {"box": "red_3", "place": [0.5423681590773821, 0.5006538081501789]}, {"box":
    "green_6", "place": [0.9216, 0.5586]}, {"box": "red_5", "place": [0.5686798837299426, 0.6031312097416209]},
    {"box": "blue_3", "place": [0.9561609532307903, 0.20887897527324784]}, {"box": "yellow_1", "place":
    [0.252, 0.383]}, {"box": "red_1", "place": [0.3978275154984232, 0.5923820898448369]}, {"box": "green_3",
    "place": [1.1264, 0.6093999999999999]}, {"box": "blue_5", "place": [1.0366311479358623, 0.11675168356713407]}]',
  cost: 28.249102, lower_bound: 25.052428, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 2.7974}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.047, 0.404]
  red_2:
    color: red
    position: [0.111, 0.384]
  red_3:
    color: red
    position: [0.252, 0.081]
  red_4:
    color: red
    position: [0.071, 0.539]
  red_5:
    color: red
    position: [0.834, 0.592]
  blue_1:
    color: blue
    position: [1.106, 0.613]
  blue_2:
    color: blue
    position: [0.932, 0.482]
  blue_3:
    color: blue
    position: [0.527, 0.681]
  blue_4:
    color: blue
    position: [0.874, 0.66]
  blue_5:
    color: blue
    position: [0.35, 0.766]
  blue_6:
    color: blue
    position: [0.638, 0.282]
  green_1:
    color: green
    position: [0.074, 0.333]
  green_2:
    color: green
    position: [0.331, 0.643]
  green_3:
    color: green
    position: [0.221, 0.558]
  green_4:
    color: green
    position: [0.438, 0.321]
  green_5:
    color: green
    position: [0.245, 0.76]
  green_6:
    color: green
    position: [0.398, 0.552]
  yellow_1:
    color: yellow
    position: [0.22, 0.032]
  yellow_2:
    color: yellow
    position: [0.707, 0.592]
  yellow_3:
    color: yellow
    position: [1.12, 0.538]
  yellow_4:
    color: yellow
    position: [0.289, 0.027]
bowls:
  bowl_1:
    center: [0.644, 0.415]
    radius: 0.064
  bowl_2:
    center: [0.688, 0.126]
    radius: 0.059
  bowl_3:
    center: [0.34, 0.307]
    radius: 0.069
  bowl_4:
    center: [0.492, 0.155]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.485, 0.57]
  radius: 0.09
- type: polygon
  color: blue
  vertices:
  - [1.02, 0.325]
  - [0.904, 0.114]
  - [1.145, 0.119]
- type: polygon
  color: green
  vertices:
  - [0.911, 0.524]
  - [1.084, 0.471]
  - [1.137, 0.644]
  - [0.964, 0.697]
- type: line
  color: yellow
  start: [0.312, 0.679]
  end: [0.252, 0.383]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 33.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
