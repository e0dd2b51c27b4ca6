task: shape_formation
id: t1_13
tier: 1
seed: 7100014
reference: {answer: '[{"box": "red_1", "place": [0.6364508497187473, 0.5616107373853763]}, {"box": "blue_2",
    "place": [0.46895108483522263, 0.4449797611592524]}, {"box": "blue_1", "place": [0.4071671842700025,
    0.38934928721783263]}, {"box": "blue_3", "place": [0.3898817308947748, 0.47067095162291495]}, {"box":
    "red_2", "place": [0.5503227271178699, 0.57066316784621]}, {"box": "red_3", "place": [0.6012264231633827,
    0.6407260947684137]}]', cost: 6.878363, lower_bound: 6.878363, bound_method: 'A* over phase, assignment
    of boxes to grid points and move order, search exhausted (admissible heuristic)', proven: true, solver: A*
    (optimal after 274 expansions) from the phase+hungarian+2opt plan, seconds: 2.9012}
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
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
