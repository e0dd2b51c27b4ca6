task: shape_formation
id: t2_04
tier: 2
seed: 7200005
reference: {answer: '[{"box": "blue_3", "place": [0.15929692952841967, 0.1300464910494133]}, {"box": "red_3",
    "place": [0.7017194780649306, 0.44468076002083623]}, {"box": "blue_4", "place": [0.2299535089505867,
    0.22729692952841962]}, {"box": "red_1", "place": [0.7366807600208363, 0.5522805219350694]}, {"box":
    "blue_1", "place": [0.13270307047158036, 0.2979535089505867]}, {"box": "blue_2", "place": [0.06204649104941329,
    0.20070307047158034]}, {"box": "red_4", "place": [0.8093192399791638, 0.40971947806493053]}, {"box":
    "red_2", "place": [0.8442805219350694, 0.5173192399791637]}]', cost: 10.090778, lower_bound: 10.090778,
  bound_method: 'A* over phase, assignment of boxes to grid points and move order, search exhausted (admissible
    heuristic)', proven: true, solver: A* (optimal after 894 expansions) from the phase+hungarian+2opt
    plan, seconds: 14.0212}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.244, 0.547]
  red_2:
    color: red
    position: [1.016, 0.235]
  red_3:
    color: red
    position: [0.284, 0.025]
  red_4:
    color: red
    position: [0.038, 0.484]
  blue_1:
    color: blue
    position: [0.38, 0.516]
  blue_2:
    color: blue
    position: [0.121, 0.349]
  blue_3:
    color: blue
    position: [1.094, 0.06]
  blue_4:
    color: blue
    position: [0.505, 0.403]
bowls:
  bowl_1:
    center: [0.166, 0.487]
    radius: 0.064
  bowl_2:
    center: [0.665, 0.698]
    radius: 0.046
shapes:
- type: circle
  color: red
  center: [0.773, 0.481]
  radius: 0.08
- type: circle
  color: blue
  center: [0.146, 0.214]
  radius: 0.085
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 25.0
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.84, 1.16]
