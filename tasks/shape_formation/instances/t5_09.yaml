task: shape_formation
id: t5_09
tier: 5
seed: 7500010
reference: {answer: '[{"box": "red_2", "place": [0.6773616017592365, 0.2076098179266394]}, {"box": "green_2",
    "place": [0.585, 0.624]}, {"box": "green_4", "place": [0.31699999999999995, 0.6706666666666666]},
    {"box": "green_3", "place": [0.45099999999999996, 0.6473333333333333]}, {"box": "blue_3", "place":
    [0.24700000000000003, 0.546]}, {"box": "blue_1", "place": [0.15633333333333338, 0.43933333333333346]},
    {"box": "blue_2", "place": [0.16433333333333322, 0.3406666666666668]}, {"box": "red_5", "place": [0.7236665329372474,
    0.09065691197128437]}, {"box": "red_4", "place": [0.8492043669031099, 0.09855508302299057]}, {"box":
    "red_1", "place": [0.8804860839900429, 0.22038932713726056]}, {"box": "green_1", "place": [0.183,
    0.694]}, {"box": "blue_6", "place": [0.36166666666666647, 0.35666666666666647]}, {"box": "blue_4",
    "place": [0.27099999999999985, 0.2500000000000001]}, {"box": "red_3", "place": [0.7742814144103635,
    0.287788859941825]}, {"box": "blue_5", "place": [0.3536666666666667, 0.4553333333333333]}]', cost: 16.686959,
  lower_bound: 15.74461, bound_method: 'the larger of the least f-value left open by A* after 200000 expansions
    and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest box,
    the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped after
    30 expansions) from the phase+hungarian+2opt plan, seconds: 0.3711}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.993, 0.163]
  red_2:
    color: red
    position: [0.603, 0.177]
  red_3:
    color: red
    position: [0.323, 0.149]
  red_4:
    color: red
    position: [1.109, 0.114]
  red_5:
    color: red
    position: [0.022, 0.029]
  blue_1:
    color: blue
    position: [0.214, 0.45]
  blue_2:
    color: blue
    position: [0.26, 0.388]
  blue_3:
    color: blue
    position: [0.726, 0.56]
  blue_4:
    color: blue
    position: [0.324, 0.086]
  blue_5:
    color: blue
    position: [0.924, 0.221]
  blue_6:
    color: blue
    position: [0.499, 0.242]
  green_1:
    color: green
    position: [1.044, 0.175]
  green_2:
    color: green
    position: [0.97, 0.272]
  green_3:
    color: green
    position: [0.66, 0.465]
  green_4:
    color: green
    position: [0.709, 0.76]
bowls:
  bowl_1:
    center: [0.848, 0.477]
    radius: 0.06
  bowl_2:
    center: [1.106, 0.308]
    radius: 0.056
  bowl_3:
    center: [0.906, 0.151]
    radius: 0.041
shapes:
- type: circle
  color: red
  center: [0.781, 0.181]
  radius: 0.107
- type: polygon
  color: blue
  vertices:
  - [0.407, 0.41]
  - [0.247, 0.546]
  - [0.111, 0.386]
  - [0.271, 0.25]
- type: line
  color: green
  start: [0.183, 0.694]
  end: [0.585, 0.624]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.851, 1.149]
