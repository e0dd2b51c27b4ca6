task: shape_formation
id: t4_02
tier: 4
seed: 7400003
reference: {answer: '[{"box": "red_1", "place": [0.7477039348619323, 0.2896781691461854]}, {"box": "blue_6",
    "place": [0.5145459889650322, 0.17299061084027864]}, {"box": "blue_3", "place": [0.43314054445136657,
    0.24390823734911624]}, {"box": "red_3", "place": [0.7912232722033032, 0.12018154098459902]}, {"box":
    "blue_1", "place": [0.6105022863649601, 0.22535328559442747]}, {"box": "blue_2", "place": [0.6190261498077632,
    0.3175776004242325]}, {"box": "blue_4", "place": [0.5169071235931509, 0.28253675809568907]}, {"box":
    "red_2", "place": [0.707890349176166, 0.18912053038083337]}, {"box": "red_4", "place": [0.8556430070568795,
    0.2828872183353726]}, {"box": "red_5", "place": [0.8825394367017192, 0.17813254115300964]}, {"box":
    "blue_5", "place": [0.5900023688961569, 0.11935371234110373]}]', cost: 14.390336, lower_bound: 13.633504,
  bound_method: 'the larger of the least f-value left open by A* after 200000 expansions and: each box
    moved once (2 handling + distance to its outline / v_max), home to the nearest box, the least start-to-outline
    distance per later empty leg', proven: false, solver: A* (stopped after 30 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2838}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.703, 0.262]
  red_2:
    color: red
    position: [0.372, 0.401]
  red_3:
    color: red
    position: [0.164, 0.486]
  red_4:
    color: red
    position: [0.973, 0.774]
  red_5:
    color: red
    position: [0.993, 0.557]
  blue_1:
    color: blue
    position: [1.075, 0.369]
  blue_2:
    color: blue
    position: [0.922, 0.755]
  blue_3:
    color: blue
    position: [0.193, 0.384]
  blue_4:
    color: blue
    position: [0.464, 0.748]
  blue_5:
    color: blue
    position: [0.891, 0.047]
  blue_6:
    color: blue
    position: [0.911, 0.638]
bowls:
  bowl_1:
    center: [1.053, 0.65]
    radius: 0.055
  bowl_2:
    center: [0.151, 0.607]
    radius: 0.055
  bowl_3:
    center: [0.129, 0.169]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.797, 0.212]
  radius: 0.092
- type: polygon
  color: blue
  vertices:
  - [0.425, 0.251]
  - [0.588, 0.109]
  - [0.629, 0.321]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 17.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.814, 1.186]
