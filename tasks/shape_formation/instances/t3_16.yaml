task: shape_formation
id: t3_16
tier: 3
seed: 7300017
reference: {answer: '[{"box": "red_3", "place": [0.2432814144103635, 0.15321114005817496]}, {"box": "blue_5",
    "place": [0.8287960986595518, 0.251866600042328]}, {"box": "red_4", "place": [0.14636160175923646,
    0.2333901820733605]}, {"box": "blue_2", "place": [0.9094116437618911, 0.18517562116988384]}, {"box":
    "red_1", "place": [0.3494860839900429, 0.22061067286273947]}, {"box": "blue_3", "place": [0.8673114152468694,
    0.34914518536967937]}, {"box": "blue_1", "place": [0.9717307350876334, 0.34257567860704524]}, {"box":
    "red_5", "place": [0.31820436690310977, 0.34244491697700946]}, {"box": "red_2", "place": [0.19266653293724734,
    0.3503430880287156]}, {"box": "blue_4", "place": [0.9977501072440544, 0.24123691481106363]}]', cost: 13.007495,
  lower_bound: 13.007495, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 180 expansions)
    from the phase+hungarian+2opt plan, seconds: 0.8124}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.695, 0.118]
  red_2:
    color: red
    position: [0.468, 0.592]
  red_3:
    color: red
    position: [0.474, 0.087]
  red_4:
    color: red
    position: [0.614, 0.326]
  red_5:
    color: red
    position: [1.084, 0.443]
  blue_1:
    color: blue
    position: [0.897, 0.639]
  blue_2:
    color: blue
    position: [0.115, 0.458]
  blue_3:
    color: blue
    position: [0.525, 0.577]
  blue_4:
    color: blue
    position: [0.123, 0.737]
  blue_5:
    color: blue
    position: [0.472, 0.517]
bowls:
  bowl_1:
    center: [0.566, 0.195]
    radius: 0.067
  bowl_2:
    center: [1.001, 0.157]
    radius: 0.053
  bowl_3:
    center: [0.343, 0.616]
    radius: 0.07
shapes:
- type: circle
  color: red
  center: [0.25, 0.26]
  radius: 0.107
- type: circle
  color: blue
  center: [0.915, 0.274]
  radius: 0.089
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 15.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.821, 1.179]
