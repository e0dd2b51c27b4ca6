task: shape_formation
id: t6_04
tier: 6
seed: 7600005
reference: {answer: '[{"box": "blue_6", "place": [0.7941823582022967, 0.6351369799221088]}, {"box": "green_3",
    "place": [0.7926, 0.2368]}, {"box": "green_1", "place": [0.8538, 0.18240000000000012]}, {"box": "red_4",
    "place": [0.4211878142353912, 0.5939093230571233]}, {"box": "red_3", "place": [0.2287404119554821,
    0.6306206284324767]}, {"box": "red_1", "place": [0.36285526703120247, 0.487802813596]}, {"box": "blue_5",
    "place": [0.6067827710390091, 0.5658523462537433]}, {"box": "green_4", "place": [0.7041999999999999,
    0.24360000000000004]}, {"box": "blue_3", "place": [0.7085157989847428, 0.5474448125281739]}, {"box":
    "red_2", "place": [0.33830027540232965, 0.6821755868250549]}, {"box": "green_6", "place": [0.7314,
    0.08719999999999999]}, {"box": "red_5", "place": [0.24391623137559457, 0.5104916480893451]}, {"box":
    "green_2", "place": [0.6702, 0.1416]}, {"box": "blue_1", "place": [0.6752909807811793, 0.6653642713536838]},
    {"box": "green_5", "place": [0.8198, 0.08040000000000005]}, {"box": "blue_2", "place": [0.8289559817258856,
    0.5379495284116522]}, {"box": "blue_4", "place": [0.7421627562048486, 0.7441780687244519]}]', cost: 19.590505,
  lower_bound: 18.389827, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.9143}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.438, 0.43]
  red_2:
    color: red
    position: [0.785, 0.478]
  red_3:
    color: red
    position: [0.349, 0.515]
  red_4:
    color: red
    position: [1.057, 0.178]
  red_5:
    color: red
    position: [0.428, 0.157]
  blue_1:
    color: blue
    position: [0.153, 0.155]
  blue_2:
    color: blue
    position: [1.164, 0.061]
  blue_3:
    color: blue
    position: [0.719, 0.416]
  blue_4:
    color: blue
    position: [1.081, 0.676]
  blue_5:
    color: blue
    position: [0.545, 0.412]
  blue_6:
    color: blue
    position: [0.764, 0.146]
  green_1:
    color: green
    position: [0.863, 0.251]
  green_2:
    color: green
    position: [0.129, 0.358]
  green_3:
    color: green
    position: [0.927, 0.582]
  green_4:
    color: green
    position: [0.638, 0.493]
  green_5:
    color: green
    position: [1.143, 0.599]
  green_6:
    color: green
    position: [0.071, 0.369]
bowls:
  bowl_1:
    center: [1.041, 0.369]
    radius: 0.066
  bowl_2:
    center: [0.254, 0.714]
    radius: 0.059
  bowl_3:
    center: [0.104, 0.527]
    radius: 0.052
  bowl_4:
    center: [0.615, 0.076]
    radius: 0.053
shapes:
- type: circle
  color: red
  center: [0.319, 0.581]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.841, 0.537]
  - [0.737, 0.755]
  - [0.6, 0.556]
- type: polygon
  color: green
  vertices:
  - [0.864, 0.213]
  - [0.711, 0.264]
  - [0.66, 0.111]
  - [0.813, 0.06]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 23.6
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.813, 1.187]
