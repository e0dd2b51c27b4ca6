task: shape_formation
id: t3_01
tier: 3
seed: 7300002
reference: {answer: '[{"box": "red_1", "place": [0.9416665329372473, 0.20565691197128436]}, {"box": "red_2",
    "place": [1.06720436690311, 0.21355508302299056]}, {"box": "red_3", "place": [1.098486083990043, 0.33538932713726055]},
    {"box": "blue_5", "place": [0.23326150136372306, 0.34656419717627185]}, {"box": "blue_2", "place":
    [0.10508448235622332, 0.3710152712419156]}, {"box": "blue_4", "place": [0.29612473184590704, 0.4609119889256378]},
    {"box": "red_4", "place": [0.8953616017592365, 0.3226098179266394]}, {"box": "blue_1", "place": [0.20679932591901545,
    0.5560338848308845]}, {"box": "red_5", "place": [0.9922814144103634, 0.402788859941825]}, {"box":
    "blue_3", "place": [0.08872995851513114, 0.5004746578252904]}]', cost: 11.431743, lower_bound: 11.431743,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 3791 expansions) from the phase+hungarian+2opt
    plan, seconds: 57.7576}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.65, 0.296]
  red_2:
    color: red
    position: [1.026, 0.222]
  red_3:
    color: red
    position: [1.007, 0.335]
  red_4:
    color: red
    position: [0.609, 0.452]
  red_5:
    color: red
    position: [0.564, 0.729]
  blue_1:
    color: blue
    position: [0.711, 0.516]
  blue_2:
    color: blue
    position: [0.443, 0.131]
  blue_3:
    color: blue
    position: [0.898, 0.651]
  blue_4:
    color: blue
    position: [0.413, 0.41]
  blue_5:
    color: blue
    position: [1.054, 0.392]
bowls:
  bowl_1:
    center: [0.442, 0.591]
    radius: 0.065
  bowl_2:
    center: [0.814, 0.273]
    radius: 0.047
  bowl_3:
    center: [1.053, 0.487]
    radius: 0.059
shapes:
- type: circle
  color: red
  center: [0.999, 0.296]
  radius: 0.107
- type: circle
  color: blue
  center: [0.186, 0.447]
  radius: 0.111
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.851, 1.149]
