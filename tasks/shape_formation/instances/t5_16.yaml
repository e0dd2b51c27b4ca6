task: shape_formation
id: t5_16
tier: 5
seed: 7500017
reference: {answer: '[{"box": "blue_4", "place": [0.6152666666666666, 0.4568]}, {"box": "green_4", "place":
    [0.5033333333333334, 0.7153333333333333]}, {"box": "green_3", "place": [0.3666666666666667, 0.7226666666666667]},
    {"box": "red_5", "place": [0.20933436854000506, 0.27230142556433473]}, {"box": "green_1", "place":
    [0.23, 0.73]}, {"box": "red_3", "place": [0.143, 0.181]}, {"box": "blue_2", "place": [0.6959333333333333,
    0.37879999999999997]}, {"box": "blue_6", "place": [0.7742, 0.4436]}, {"box": "green_2", "place": [0.64,
    0.708]}, {"box": "blue_3", "place": [0.7080666666666666, 0.6012]}, {"box": "red_2", "place": [0.31666563145999493,
    0.23742738422007742]}, {"box": "blue_1", "place": [0.7887333333333333, 0.5232]}, {"box": "red_4",
    "place": [0.31666563145999493, 0.12457261577992254]}, {"box": "blue_5", "place": [0.6298, 0.5364]},
    {"box": "red_1", "place": [0.20933436854000495, 0.08969857443566528]}]', cost: 16.911546, lower_bound: 15.837428,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.5245}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.547, 0.411]
  red_2:
    color: red
    position: [0.628, 0.64]
  red_3:
    color: red
    position: [0.143, 0.582]
  red_4:
    color: red
    position: [1.026, 0.339]
  red_5:
    color: red
    position: [0.207, 0.759]
  blue_1:
    color: blue
    position: [1.088, 0.025]
  blue_2:
    color: blue
    position: [0.67, 0.175]
  blue_3:
    color: blue
    position: [0.848, 0.752]
  blue_4:
    color: blue
    position: [0.522, 0.042]
  blue_5:
    color: blue
    position: [0.261, 0.076]
  blue_6:
    color: blue
    position: [0.789, 0.306]
  green_1:
    color: green
    position: [0.373, 0.583]
  green_2:
    color: green
    position: [0.997, 0.71]
  green_3:
    color: green
    position: [0.363, 0.639]
  green_4:
    color: green
    position: [0.699, 0.407]
bowls:
  bowl_1:
    center: [0.337, 0.358]
    radius: 0.067
  bowl_2:
    center: [0.911, 0.073]
    radius: 0.052
  bowl_3:
    center: [0.333, 0.513]
    radius: 0.048
shapes:
- type: circle
  color: red
  center: [0.239, 0.181]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.704, 0.371]
  - [0.821, 0.492]
  - [0.7, 0.609]
  - [0.583, 0.488]
- type: line
  color: green
  start: [0.23, 0.73]
  end: [0.64, 0.708]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 20.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.821, 1.179]
