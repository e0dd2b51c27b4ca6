task: shape_formation
id: t6_05
tier: 6
seed: 7600006
reference: {answer: '[{"box": "red_2", "place": [0.7928552670312025, 0.398802813596]}, {"box": "blue_2",
    "place": [0.5012991127275263, 0.5882470721527651]}, {"box": "blue_4", "place": [0.3870746784483373,
    0.5953558654984339]}, {"box": "blue_1", "place": [0.43466355570250237, 0.6789315520138877]}, {"box":
    "blue_5", "place": [0.3416020989464899, 0.49241793827447156]}, {"box": "green_1", "place": [0.3378,
    0.20473333333333332]}, {"box": "green_3", "place": [0.3974000000000001, 0.27419999999999994]}, {"box":
    "blue_3", "place": [0.4375210503044343, 0.493218867221477]}, {"box": "green_4", "place": [0.3319333333333333,
    0.10580000000000002]}, {"box": "red_5", "place": [0.6739162313755945, 0.42149164808934514]}, {"box":
    "red_1", "place": [0.8511878142353912, 0.5049093230571233]}, {"box": "red_4", "place": [0.7683002754023296,
    0.5931755868250549]}, {"box": "green_5", "place": [0.4466, 0.0698]}, {"box": "blue_6", "place": [0.5493609746083926,
    0.505701001630401]}, {"box": "green_2", "place": [0.5120666666666667, 0.2382]}, {"box": "red_3", "place":
    [0.658740411955482, 0.5416206284324767]}, {"box": "green_6", "place": [0.5062, 0.13926666666666665]}]',
  cost: 18.989646, lower_bound: 17.26412, bound_method: 'the larger of the least f-value left open by
    A* after 200000 expansions and: each box moved once (2 handling + distance to its outline / v_max),
    home to the nearest box, the least start-to-outline distance per later empty leg', proven: false,
  solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt plan, seconds: 0.9138}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.117, 0.511]
  red_2:
    color: red
    position: [0.971, 0.045]
  red_3:
    color: red
    position: [0.445, 0.254]
  red_4:
    color: red
    position: [1.028, 0.63]
  red_5:
    color: red
    position: [0.454, 0.069]
  blue_1:
    color: blue
    position: [0.383, 0.659]
  blue_2:
    color: blue
    position: [0.681, 0.422]
  blue_3:
    color: blue
    position: [0.296, 0.305]
  blue_4:
    color: blue
    position: [0.36, 0.591]
  blue_5:
    color: blue
    position: [0.138, 0.657]
  blue_6:
    color: blue
    position: [1.046, 0.129]
  green_1:
    color: green
    position: [0.076, 0.662]
  green_2:
    color: green
    position: [0.837, 0.76]
  green_3:
    color: green
    position: [0.378, 0.306]
  green_4:
    color: green
    position: [0.073, 0.306]
  green_5:
    color: green
    position: [0.968, 0.778]
  green_6:
    color: green
    position: [0.894, 0.653]
bowls:
  bowl_1:
    center: [0.093, 0.477]
    radius: 0.06
  bowl_2:
    center: [0.867, 0.139]
    radius: 0.054
  bowl_3:
    center: [0.671, 0.693]
    radius: 0.064
  bowl_4:
    center: [0.3, 0.673]
    radius: 0.058
shapes:
- type: circle
  color: red
  center: [0.749, 0.492]
  radius: 0.103
- type: polygon
  color: blue
  vertices:
  - [0.428, 0.688]
  - [0.337, 0.482]
  - [0.561, 0.507]
- type: polygon
  color: green
  vertices:
  - [0.481, 0.059]
  - [0.535, 0.231]
  - [0.363, 0.285]
  - [0.309, 0.113]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 22.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.822, 1.178]
