task: shape_formation
id: t3_06
tier: 3
seed: 7300007
reference: {answer: '[{"box": "red_5", "place": [0.45186410527543824, 0.4128976178934216]}, {"box": "blue_1",
    "place": [0.7137404119554821, 0.3396206284324767]}, {"box": "red_2", "place": [0.6461799289367057,
    0.4499653437093124]}, {"box": "red_4", "place": [0.5872810463227676, 0.557102013456466]}, {"box":
    "blue_3", "place": [0.8233002754023298, 0.39117558682505493]}, {"box": "blue_5", "place": [0.9061878142353913,
    0.3029093230571233]}, {"box": "red_3", "place": [0.46718726274817324, 0.5341928990165836]}, {"box":
    "blue_4", "place": [0.8478552670312025, 0.19680281359599996]}, {"box": "red_1", "place": [0.5624876567169155,
    0.3608421259242164]}, {"box": "blue_2", "place": [0.7289162313755946, 0.21949164808934513]}]', cost: 13.611052,
  lower_bound: 13.611052, bound_method: 'A* over phase, assignment of boxes to grid points and move order,
    search exhausted (admissible heuristic)', proven: true, solver: A* (optimal after 2007 expansions)
    from the phase+hungarian+2opt plan, seconds: 69.6799}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [1.072, 0.205]
  red_2:
    color: red
    position: [0.827, 0.374]
  red_3:
    color: red
    position: [1.036, 0.601]
  red_4:
    color: red
    position: [0.891, 0.764]
  red_5:
    color: red
    position: [1.098, 0.084]
  blue_1:
    color: blue
    position: [0.082, 0.493]
  blue_2:
    color: blue
    position: [0.126, 0.444]
  blue_3:
    color: blue
    position: [0.6, 0.774]
  blue_4:
    color: blue
    position: [0.158, 0.61]
  blue_5:
    color: blue
    position: [1.146, 0.585]
bowls:
  bowl_1:
    center: [0.813, 0.709]
    radius: 0.06
  bowl_2:
    center: [0.366, 0.145]
    radius: 0.049
  bowl_3:
    center: [1.025, 0.392]
    radius: 0.051
shapes:
- type: circle
  color: red
  center: [0.543, 0.463]
  radius: 0.104
- type: circle
  color: blue
  center: [0.804, 0.29]
  radius: 0.103
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 16.4
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.845, 1.155]
