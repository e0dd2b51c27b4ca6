task: shape_formation
id: t2_18
tier: 2
seed: 7200019
reference: {answer: '[{"box": "blue_4", "place": [0.33141080752213853, 0.24626444544398873]}, {"box":
    "blue_2", "place": [0.2942644454439887, 0.3605891924778615]}, {"box": "blue_1", "place": [0.40858919247786146,
    0.3977355545560113]}, {"box": "red_2", "place": [0.6574115563551909, 0.3581286460177109]}, {"box":
    "red_1", "place": [0.6871286460177108, 0.44958844364480904]}, {"box": "red_4", "place": [0.778588443644809,
    0.4198713539822892]}, {"box": "red_3", "place": [0.7488713539822891, 0.328411556355191]}, {"box":
    "blue_3", "place": [0.44573555455601127, 0.2834108075221386]}]', cost: 8.514009, lower_bound: 8.514009,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 917 expansions) from the phase+hungarian+2opt
    plan, seconds: 1.3325}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.59, 0.468]
  red_2:
    color: red
    position: [0.321, 0.506]
  red_3:
    color: red
    position: [0.964, 0.318]
  red_4:
    color: red
    position: [0.683, 0.776]
  blue_1:
    color: blue
    position: [0.299, 0.608]
  blue_2:
    color: blue
    position: [0.082, 0.517]
  blue_3:
    color: blue
    position: [1.086, 0.204]
  blue_4:
    color: blue
    position: [0.243, 0.109]
bowls:
  bowl_1:
    center: [0.952, 0.107]
    radius: 0.063
  bowl_2:
    center: [0.116, 0.616]
    radius: 0.067
shapes:
- type: circle
  color: red
  center: [0.718, 0.389]
  radius: 0.068
- type: circle
  color: blue
  center: [0.37, 0.322]
  radius: 0.085
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.812, 1.188]
