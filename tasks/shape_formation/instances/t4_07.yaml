task: shape_formation
id: t4_07
tier: 4
seed: 7400008
reference: {answer: '[{"box": "blue_3", "place": [0.48982729648634316, 0.614154952159744]}, {"box": "red_1",
    "place": [0.2676606064612543, 0.35798663433620265]}, {"box": "blue_4", "place": [0.38147845586561685,
    0.5505506321019986]}, {"box": "blue_1", "place": [0.3782221787946264, 0.6186591945777954]}, {"box":
    "red_2", "place": [0.35933939353874567, 0.32819839068798284]}, {"box": "blue_2", "place": [0.49065916779363034,
    0.4881645606134129]}, {"box": "red_3", "place": [0.35933939353874567, 0.2318016093120172]}, {"box":
    "red_4", "place": [0.2676606064612543, 0.20201336566379743]}, {"box": "blue_5", "place": [0.43341810519975776,
    0.4516655304850766]}, {"box": "blue_6", "place": [0.5501722646416737, 0.5826853614897172]}, {"box":
    "red_5", "place": [0.21099999999999997, 0.28]}]', cost: 13.368643, lower_bound: 12.896371, bound_method: 'the
    larger of the least f-value left open by A* after 200000 expansions and: each box moved once (2 handling
    + distance to its outline / v_max), home to the nearest box, the least start-to-outline distance per
    later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2998}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.463, 0.725]
  red_2:
    color: red
    position: [0.928, 0.609]
  red_3:
    color: red
    position: [0.98, 0.552]
  red_4:
    color: red
    position: [0.345, 0.275]
  red_5:
    color: red
    position: [0.9, 0.756]
  blue_1:
    color: blue
    position: [0.375, 0.712]
  blue_2:
    color: blue
    position: [0.553, 0.275]
  blue_3:
    color: blue
    position: [0.716, 0.075]
  blue_4:
    color: blue
    position: [0.428, 0.433]
  blue_5:
    color: blue
    position: [0.512, 0.112]
  blue_6:
    color: blue
    position: [1.084, 0.303]
bowls:
  bowl_1:
    center: [0.671, 0.277]
    radius: 0.043
  bowl_2:
    center: [0.577, 0.68]
    radius: 0.061
  bowl_3:
    center: [1.086, 0.526]
    radius: 0.064
shapes:
- type: circle
  color: red
  center: [0.293, 0.28]
  radius: 0.082
- type: polygon
  color: blue
  vertices:
  - [0.449, 0.422]
  - [0.568, 0.611]
  - [0.345, 0.62]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.1
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.805, 1.195]
