task: shape_formation
id: t2_05
tier: 2
seed: 7200006
reference: {answer: '[{"box": "blue_2", "place": [0.3224, 0.4554]}, {"box": "blue_4", "place": [0.2274,
    0.4776]}, {"box": "red_4", "place": [0.656, 0.127]}, {"box": "red_1", "place": [0.734, 0.205]}, {"box":
    "red_2", "place": [0.812, 0.127]}, {"box": "blue_1", "place": [0.3446, 0.5504]}, {"box": "red_3",
    "place": [0.734, 0.049]}, {"box": "blue_3", "place": [0.2496, 0.5726]}]', cost: 10.62086, lower_bound: 7.854069,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0024}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.152, 0.595]
  red_2:
    color: red
    position: [1.068, 0.391]
  red_3:
    color: red
    position: [0.296, 0.074]
  red_4:
    color: red
    position: [0.08, 0.419]
  blue_1:
    color: blue
    position: [0.944, 0.346]
  blue_2:
    color: blue
    position: [0.679, 0.078]
  blue_3:
    color: blue
    position: [0.758, 0.165]
  blue_4:
    color: blue
    position: [0.256, 0.168]
bowls:
  bowl_1:
    center: [0.649, 0.504]
    radius: 0.064
  bowl_2:
    center: [1.12, 0.706]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.734, 0.127]
  radius: 0.078
- type: circle
  color: blue
  center: [0.286, 0.514]
  radius: 0.069
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
