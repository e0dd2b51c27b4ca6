task: shape_formation
id: t4_17
tier: 4
seed: 7400018
reference: {answer: '[{"box": "blue_3", "place": [0.4823951562835877, 0.47073326068592813]}, {"box": "red_4",
    "place": [0.26125854264527215, 0.40133995705772907]}, {"box": "blue_4", "place": [0.3182591951343848,
    0.6263987080257295]}, {"box": "red_1", "place": [0.1659721101251859, 0.46181056592911407]}, {"box":
    "red_3", "place": [0.07901601653165141, 0.3898742291678261]}, {"box": "red_5", "place": [0.12056062768201627,
    0.2849445191518066]}, {"box": "red_2", "place": [0.23319270301587416, 0.2920307286935242]}, {"box":
    "blue_1", "place": [0.40285961874786647, 0.5382941248542928]}, {"box": "blue_2", "place": [0.5163467191194648,
    0.5880658675452093]}, {"box": "blue_5", "place": [0.5354853580713513, 0.691133485764598]}, {"box":
    "blue_6", "place": [0.4169569562347607, 0.6616264152651936]}]', cost: 14.150571, lower_bound: 13.836132,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.3401}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.107, 0.762]
  red_2:
    color: red
    position: [0.182, 0.303]
  red_3:
    color: red
    position: [0.08, 0.433]
  red_4:
    color: red
    position: [1.134, 0.263]
  red_5:
    color: red
    position: [0.07, 0.19]
  blue_1:
    color: blue
    position: [0.366, 0.081]
  blue_2:
    color: blue
    position: [1.051, 0.307]
  blue_3:
    color: blue
    position: [1.119, 0.186]
  blue_4:
    color: blue
    position: [0.307, 0.219]
  blue_5:
    color: blue
    position: [0.9, 0.537]
  blue_6:
    color: blue
    position: [1.103, 0.441]
bowls:
  bowl_1:
    center: [0.84, 0.709]
    radius: 0.05
  bowl_2:
    center: [0.741, 0.471]
    radius: 0.045
  bowl_3:
    center: [1.057, 0.114]
    radius: 0.056
shapes:
- type: circle
  color: red
  center: [0.172, 0.366]
  radius: 0.096
- type: polygon
  color: blue
  vertices:
  - [0.479, 0.459]
  - [0.547, 0.694]
  - [0.31, 0.635]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.834, 1.166]
