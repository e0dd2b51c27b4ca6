task: shape_formation
id: t2_15
tier: 2
seed: 7200016
reference: {answer: '[{"box": "blue_1", "place": [0.9729, 0.3058]}, {"box": "blue_3", "place": [1.0722,
    0.3469]}, {"box": "red_4", "place": [0.8118, 0.6294]}, {"box": "blue_4", "place": [0.9318, 0.4051]},
    {"box": "red_3", "place": [0.7214, 0.5502]}, {"box": "red_2", "place": [0.6422, 0.6406]}, {"box":
    "red_1", "place": [0.7326, 0.7198]}, {"box": "blue_2", "place": [1.0311, 0.4462]}]', cost: 10.143583,
  lower_bound: 7.584008, bound_method: 'each box off its outline moved once (2 handling + distance to
    its outline band / v_max), plus home to the nearest box and the least start-to-outline gap per later
    empty leg', proven: false, solver: even-slots+hungarian+2opt, seconds: 0.0016}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.245, 0.776]
  red_2:
    color: red
    position: [0.162, 0.693]
  red_3:
    color: red
    position: [0.514, 0.229]
  red_4:
    color: red
    position: [1.146, 0.422]
  blue_1:
    color: blue
    position: [0.726, 0.125]
  blue_2:
    color: blue
    position: [0.859, 0.671]
  blue_3:
    color: blue
    position: [0.83, 0.049]
  blue_4:
    color: blue
    position: [0.253, 0.549]
bowls:
  bowl_1:
    center: [1.055, 0.269]
    radius: 0.052
  bowl_2:
    center: [0.463, 0.517]
    radius: 0.052
shapes:
- type: circle
  color: red
  center: [0.727, 0.635]
  radius: 0.085
- type: circle
  color: blue
  center: [1.002, 0.376]
  radius: 0.076
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
on_shape_tolerance: 0.01
spacing_band: [0.8, 1.2]
