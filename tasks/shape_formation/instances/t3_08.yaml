task: shape_formation
id: t3_08
tier: 3
seed: 7300009
reference: {answer: '[{"box": "blue_5", "place": [0.5482, 0.1983]}, {"box": "red_3", "place": [0.8089,
    0.2738]}, {"box": "blue_1", "place": [0.6475, 0.2591]}, {"box": "red_5", "place": [0.8684, 0.1643]},
    {"box": "red_1", "place": [0.8947, 0.3642]}, {"box": "red_2", "place": [1.0072, 0.3106]}, {"box":
    "blue_4", "place": [0.6203, 0.3723]}, {"box": "blue_3", "place": [0.5043, 0.3814]}, {"box": "blue_2",
    "place": [0.4597, 0.2739]}, {"box": "red_4", "place": [0.9909, 0.187]}]', cost: 12.263603, lower_bound: 9.197325,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.025}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.587, 0.675]
  red_2:
    color: red
    position: [0.952, 0.699]
  red_3:
    color: red
    position: [0.323, 0.321]
  red_4:
    color: red
    position: [0.042, 0.261]
  red_5:
    color: red
    position: [0.66, 0.166]
  blue_1:
    color: blue
    position: [0.735, 0.337]
  blue_2:
    color: blue
    position: [0.281, 0.767]
  blue_3:
    color: blue
    position: [0.437, 0.689]
  blue_4:
    color: blue
    position: [0.99, 0.776]
  blue_5:
    color: blue
    position: [0.617, 0.034]
bowls:
  bowl_1:
    center: [0.719, 0.565]
    radius: 0.051
  bowl_2:
    center: [1.056, 0.438]
    radius: 0.066
  bowl_3:
    center: [1.071, 0.628]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.914, 0.26]
  radius: 0.106
- type: circle
  color: blue
  center: [0.556, 0.297]
  radius: 0.099
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
