task: shape_formation
id: t1_13
tier: 1
seed: 7100014
reference: {answer: '[{"box": "red_1", "place": [0.6452, 0.5823]}, {"box": "blue_2", "place": [0.4684,
    0.4474]}, {"box": "blue_1", "place": [0.4096, 0.3886]}, {"box": "blue_3", "place": [0.3881, 0.4689]},
    {"box": "red_2", "place": [0.5639, 0.5527]}, {"box": "red_3", "place": [0.5789, 0.638]}]', cost: 6.889059,
  lower_bound: 5.795743, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0185}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.063, 0.413]
  red_2:
    color: red
    position: [0.249, 0.418]
  red_3:
    color: red
    position: [0.348, 0.74]
  blue_1:
    color: blue
    position: [0.319, 0.304]
  blue_2:
    color: blue
    position: [0.962, 0.359]
  blue_3:
    color: blue
    position: [0.185, 0.245]
bowls:
  bowl_1:
    center: [0.952, 0.244]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.596, 0.591]
  radius: 0.05
- type: circle
  color: blue
  center: [0.422, 0.435]
  radius: 0.048
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
