task: shape_formation
id: t2_07
tier: 2
seed: 7200008
reference: {answer: '[{"box": "red_1", "place": [1.017772779021357, 0.33293746501655386]}, {"box": "blue_1",
    "place": [0.1676740981921955, 0.3626740981921954]}, {"box": "red_2", "place": [1.128062534983446,
    0.36877277902135724]}, {"box": "blue_3", "place": [0.27232590180780447, 0.3626740981921954]}, {"box":
    "red_4", "place": [0.9819374650165538, 0.44322722097864287]}, {"box": "blue_4", "place": [0.2723259018078045,
    0.4673259018078045]}, {"box": "blue_2", "place": [0.16767409819219548, 0.4673259018078045]}, {"box":
    "red_3", "place": [1.0922272209786428, 0.4790625349834462]}]', cost: 11.000831, lower_bound: 11.000831,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 266 expansions) from the phase+hungarian+2opt
    plan, seconds: 0.2161}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.554, 0.151]
  red_2:
    color: red
    position: [0.197, 0.418]
  red_3:
    color: red
    position: [0.333, 0.679]
  red_4:
    color: red
    position: [0.288, 0.547]
  blue_1:
    color: blue
    position: [0.897, 0.038]
  blue_2:
    color: blue
    position: [0.279, 0.664]
  blue_3:
    color: blue
    position: [0.974, 0.053]
  blue_4:
    color: blue
    position: [0.814, 0.343]
bowls:
  bowl_1:
    center: [0.839, 0.218]
    radius: 0.053
  bowl_2:
    center: [0.071, 0.399]
    radius: 0.05
shapes:
- type: circle
  color: red
  center: [1.055, 0.406]
  radius: 0.082
- type: circle
  color: blue
  center: [0.22, 0.415]
  radius: 0.074
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.827, 1.173]
