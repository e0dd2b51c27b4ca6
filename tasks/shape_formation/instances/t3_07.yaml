task: shape_formation
id: t3_07
tier: 3
seed: 7300008
reference: {answer: '[{"box": "blue_2", "place": [0.5318275154984232, 0.29261791015516303]}, {"box": "blue_5",
    "place": [0.6133488532423618, 0.22517759444145558]}, {"box": "red_2", "place": [0.17087945351187983,
    0.572546142982859]}, {"box": "blue_1", "place": [0.5707755884518904, 0.3909895132951814]}, {"box":
    "red_5", "place": [0.27262054648812023, 0.539488457958615]}, {"box": "blue_3", "place": [0.676368159077382,
    0.38434619184982105]}, {"box": "blue_4", "place": [0.7026798837299426, 0.28186879025837897]}, {"box":
    "red_4", "place": [0.2726205464881202, 0.43251154204138487]}, {"box": "red_1", "place": [0.1708794535118797,
    0.39945385701714103]}, {"box": "red_3", "place": [0.10800000000000001, 0.486]}]', cost: 11.441428,
  lower_bound: 11.441428, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 1940 expansions)
    from the phase+hungarian+2opt plan, seconds: 28.6142}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.232, 0.284]
  red_2:
    color: red
    position: [0.689, 0.094]
  red_3:
    color: red
    position: [0.144, 0.327]
  red_4:
    color: red
    position: [0.731, 0.141]
  red_5:
    color: red
    position: [0.876, 0.623]
  blue_1:
    color: blue
    position: [0.116, 0.683]
  blue_2:
    color: blue
    position: [0.296, 0.021]
  blue_3:
    color: blue
    position: [0.479, 0.621]
  blue_4:
    color: blue
    position: [1.174, 0.312]
  blue_5:
    color: blue
    position: [0.384, 0.068]
bowls:
  bowl_1:
    center: [1.021, 0.496]
    radius: 0.067
  bowl_2:
    center: [0.952, 0.346]
    radius: 0.049
  bowl_3:
    center: [0.202, 0.065]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.199, 0.486]
  radius: 0.091
- type: circle
  color: blue
  center: [0.619, 0.315]
  radius: 0.09
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 13.8
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.823, 1.177]
