task: shape_formation
id: t3_08
tier: 3
seed: 7300009
reference: {answer: '[{"box": "blue_5", "place": [0.549783738566598, 0.1981953538856011]}, {"box": "red_4",
    "place": [0.8113301849203651, 0.2863611280394746]}, {"box": "blue_1", "place": [0.648047872102937,
    0.260555669284217]}, {"box": "red_1", "place": [0.9073442049298928, 0.3657908332133968]}, {"box":
    "red_2", "place": [1.0125563075041546, 0.2990212025845759]}, {"box": "blue_4", "place": [0.6191049749851203,
    0.37328081103480315]}, {"box": "blue_3", "place": [0.5029531472970794, 0.3805884646246995]}, {"box":
    "blue_2", "place": [0.4601102670482656, 0.27237970117067933]}, {"box": "red_3", "place": [0.8572023597322265,
    0.1705012398967864]}, {"box": "red_5", "place": [0.9815669429133612, 0.17832559626576638]}]', cost: 12.205146,
  lower_bound: 12.205146, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 833 expansions)
    from the phase+hungarian+2opt plan, seconds: 21.361}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.587, 0.675]
  red_2:
    color: red
    position: [0.952, 0.699]
  red_3:
    color: red
    position: [0.323, 0.321]
  red_4:
    color: red
    position: [0.042, 0.261]
  red_5:
    color: red
    position: [0.66, 0.166]
  blue_1:
    color: blue
    position: [0.735, 0.337]
  blue_2:
    color: blue
    position: [0.281, 0.767]
  blue_3:
    color: blue
    position: [0.437, 0.689]
  blue_4:
    color: blue
    position: [0.99, 0.776]
  blue_5:
    color: blue
    position: [0.617, 0.034]
bowls:
  bowl_1:
    center: [0.719, 0.565]
    radius: 0.051
  bowl_2:
    center: [1.056, 0.438]
    radius: 0.066
  bowl_3:
    center: [1.071, 0.628]
    radius: 0.045
shapes:
- type: circle
  color: red
  center: [0.914, 0.26]
  radius: 0.106
- type: circle
  color: blue
  center: [0.556, 0.297]
  radius: 0.099
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 14.7
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.839, 1.161]
