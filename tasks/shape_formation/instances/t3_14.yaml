task: shape_formation
id: t3_14
tier: 3
seed: 7300015
reference: {answer: '[{"box": "blue_1", "place": [0.28965815752753926, 0.09119930042874456]}, {"box":
    "blue_2", "place": [0.19817310072600824, 0.16688232139634968]}, {"box": "blue_4", "place": [0.24188149370712134,
    0.2772771204757035]}, {"box": "red_2", "place": [0.46886410527543826, 0.6038976178934217]}, {"box":
    "red_4", "place": [0.48418726274817325, 0.7251928990165837]}, {"box": "red_1", "place": [0.6042810463227676,
    0.7481020134564661]}, {"box": "red_5", "place": [0.6631799289367057, 0.6409653437093125]}, {"box":
    "red_3", "place": [0.5794876567169155, 0.5518421259242164]}, {"box": "blue_3", "place": [0.3899074250747133,
    0.15481942017884745]}, {"box": "blue_5", "place": [0.3603798229646177, 0.2698218375203547]}]', cost: 10.937702,
  lower_bound: 10.937702, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 15040 expansions)
    from the phase+hungarian+2opt plan, seconds: 15.8953}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.355, 0.758]
  red_2:
    color: red
    position: [0.133, 0.708]
  red_3:
    color: red
    position: [0.58, 0.448]
  red_4:
    color: red
    position: [0.302, 0.704]
  red_5:
    color: red
    position: [1.035, 0.599]
  blue_1:
    color: blue
    position: [0.887, 0.031]
  blue_2:
    color: blue
    position: [0.232, 0.186]
  blue_3:
    color: blue
    position: [1.144, 0.085]
  blue_4:
    color: blue
    position: [0.074, 0.224]
  blue_5:
    color: blue
    position: [0.556, 0.15]
bowls:
  bowl_1:
    center: [0.709, 0.393]
    radius: 0.062
  bowl_2:
    center: [0.927, 0.451]
    radius: 0.05
  bowl_3:
    center: [0.865, 0.267]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.56, 0.654]
  radius: 0.104
- type: circle
  color: blue
  center: [0.296, 0.192]
  radius: 0.101
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.2
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.842, 1.158]
