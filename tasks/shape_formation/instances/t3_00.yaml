task: shape_formation
id: t3_00
tier: 3
seed: 7300001
reference: {answer: '[{"box": "blue_5", "place": [0.8062397616569111, 0.3081661587793167]}, {"box": "blue_2",
    "place": [0.9130055830671308, 0.3148832949074032]}, {"box": "blue_3", "place": [0.9396096602158308,
    0.4184993342943057]}, {"box": "red_2", "place": [0.2680516996273009, 0.3316118601836893]}, {"box":
    "red_3", "place": [0.3412824378196175, 0.4095946757456483]}, {"box": "blue_1", "place": [0.7668589323372945,
    0.4076307797320018]}, {"box": "red_4", "place": [0.2897459155324216, 0.5033392617744078]}, {"box":
    "blue_4", "place": [0.8492860627228325, 0.47582043228697274]}, {"box": "red_1", "place": [0.1846638549046516,
    0.48329378663951067]}, {"box": "red_5", "place": [0.1712560921160084, 0.37716041565674396]}]', cost: 10.648302,
  lower_bound: 10.648302, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 5421 expansions)
    from the phase+hungarian+2opt plan, seconds: 17.7411}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.029, 0.778]
  red_2:
    color: red
    position: [1.016, 0.361]
  red_3:
    color: red
    position: [0.579, 0.156]
  red_4:
    color: red
    position: [0.823, 0.696]
  red_5:
    color: red
    position: [0.098, 0.364]
  blue_1:
    color: blue
    position: [0.568, 0.449]
  blue_2:
    color: blue
    position: [0.86, 0.211]
  blue_3:
    color: blue
    position: [0.97, 0.42]
  blue_4:
    color: blue
    position: [0.369, 0.519]
  blue_5:
    color: blue
    position: [0.578, 0.03]
bowls:
  bowl_1:
    center: [0.646, 0.577]
    radius: 0.042
  bowl_2:
    center: [0.5, 0.242]
    radius: 0.046
  bowl_3:
    center: [0.569, 0.732]
    radius: 0.066
shapes:
- type: circle
  color: red
  center: [0.251, 0.421]
  radius: 0.091
- type: circle
  color: blue
  center: [0.855, 0.385]
  radius: 0.091
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 12.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.825, 1.175]
