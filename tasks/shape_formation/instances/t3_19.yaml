task: shape_formation
id: t3_19
tier: 3
seed: 7300020
reference: {answer: '[{"box": "red_2", "place": [0.8979, 0.5838]}, {"box": "blue_5", "place": [0.5465,
    0.5804]}, {"box": "red_4", "place": [0.7973, 0.5597]}, {"box": "blue_1", "place": [0.4346, 0.5375]},
    {"box": "blue_2", "place": [0.3591, 0.6307]}, {"box": "red_1", "place": [0.7433, 0.6479]}, {"box":
    "blue_4", "place": [0.4244, 0.7312]}, {"box": "red_5", "place": [0.8105, 0.7266]}, {"box": "red_3",
    "place": [0.906, 0.687]}, {"box": "blue_3", "place": [0.5403, 0.7002]}]', cost: 11.925855, lower_bound: 9.556936,
  bound_method: 'each box off its outline moved once (2 handling + distance to its outline band / v_max),
    plus home to the nearest box and the least start-to-outline gap per later empty leg', proven: false,
  solver: even-slots+hungarian+2opt, seconds: 0.0187}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.074, 0.269]
  red_2:
    color: red
    position: [0.947, 0.161]
  red_3:
    color: red
    position: [1.134, 0.277]
  red_4:
    color: red
    position: [0.755, 0.425]
  red_5:
    color: red
    position: [0.198, 0.662]
  blue_1:
    color: blue
    position: [0.746, 0.486]
  blue_2:
    color: blue
    position: [0.109, 0.451]
  blue_3:
    color: blue
    position: [1.042, 0.5]
  blue_4:
    color: blue
    position: [0.633, 0.726]
  blue_5:
    color: blue
    position: [0.871, 0.481]
bowls:
  bowl_1:
    center: [1.096, 0.183]
    radius: 0.064
  bowl_2:
    center: [0.629, 0.602]
    radius: 0.052
  bowl_3:
    center: [0.195, 0.425]
    radius: 0.057
shapes:
- type: circle
  color: red
  center: [0.831, 0.641]
  radius: 0.088
- type: circle
  color: blue
  center: [0.461, 0.636]
  radius: 0.102
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
