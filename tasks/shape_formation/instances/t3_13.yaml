task: shape_formation
id: t3_13
tier: 3
seed: 7300014
reference: {answer: '[{"box": "blue_1", "place": [0.8673633688294009, 0.4727358494285885]}, {"box": "blue_2",
    "place": [0.9462272407288188, 0.5567173431106981]}, {"box": "red_1", "place": [0.431274552520932,
    0.354530657487916]}, {"box": "red_5", "place": [0.3791716948239867, 0.25975591117312624]}, {"box":
    "red_2", "place": [0.27293488627723017, 0.2800216662545607]}, {"box": "red_3", "place": [0.25937978543596457,
    0.3873213380173578]}, {"box": "blue_3", "place": [0.7631219453557013, 0.521788139938032]}, {"box":
    "red_4", "place": [0.3572390809418867, 0.4333704270670394]}, {"box": "blue_4", "place": [0.7775610745127016,
    0.6360856163810115]}, {"box": "blue_5", "place": [0.8907263705733771, 0.6576730511416699]}]', cost: 10.176068,
  lower_bound: 10.176068, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 4241 expansions)
    from the phase+hungarian+2opt plan, seconds: 11.3059}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.071, 0.566]
  red_2:
    color: red
    position: [0.373, 0.124]
  red_3:
    color: red
    position: [0.149, 0.354]
  red_4:
    color: red
    position: [0.715, 0.552]
  red_5:
    color: red
    position: [0.501, 0.337]
  blue_1:
    color: blue
    position: [0.759, 0.32]
  blue_2:
    color: blue
    position: [0.807, 0.33]
  blue_3:
    color: blue
    position: [0.147, 0.032]
  blue_4:
    color: blue
    position: [0.505, 0.686]
  blue_5:
    color: blue
    position: [0.61, 0.667]
bowls:
  bowl_1:
    center: [0.921, 0.259]
    radius: 0.062
  bowl_2:
    center: [0.416, 0.661]
    radius: 0.058
  bowl_3:
    center: [0.514, 0.08]
    radius: 0.06
shapes:
- type: circle
  color: red
  center: [0.34, 0.343]
  radius: 0.092
- type: circle
  color: blue
  center: [0.849, 0.569]
  radius: 0.098
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 12.3
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.827, 1.173]
