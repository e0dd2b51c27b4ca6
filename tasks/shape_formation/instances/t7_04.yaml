task: shape_formation
id: t7_04
tier: 7
seed: 7700005
reference: {answer: '[{"box": "green_3", "place": [0.592, 0.432]}, {"box": "yellow_3", "place": [0.127,
    0.48133333333333334]}, {"box": "green_2", "place": [0.374, 0.596]}, {"box": "blue_3", "place": [0.4525175760600113,
    0.2859607505047673]}, {"box": "green_5", "place": [0.392, 0.4686666666666666]}, {"box": "yellow_2",
    "place": [0.209, 0.5506666666666666]}, {"box": "red_4", "place": [0.8070623433252059, 0.41838616419728153]},
    {"box": "yellow_4", "place": [0.291, 0.62]}, {"box": "green_4", "place": [0.5013333333333334, 0.614]},
    {"box": "red_3", "place": [0.7146825098062871, 0.40076376847429507]}, {"box": "red_2", "place": [0.8523691761051583,
    0.3359733413148557]}, {"box": "green_1", "place": [0.574, 0.5593333333333333]}, {"box": "blue_1",
    "place": [0.5649103876049717, 0.32623126155373416]}, {"box": "blue_4", "place": [0.5539049204444603,
    0.18716217652545303]}, {"box": "yellow_1", "place": [0.044999999999999984, 0.412]}, {"box": "blue_2",
    "place": [0.32656503646511337, 0.22598335069767303]}, {"box": "blue_5", "place": [0.4175151725982382,
    0.14888957708468853]}, {"box": "green_6", "place": [0.4646666666666667, 0.41400000000000003]}, {"box":
    "red_1", "place": [0.702895465596491, 0.3074597060718628]}, {"box": "red_5", "place": [0.787990505166858,
    0.26741701994170486]}, {"box": "blue_6", "place": [0.5325013793271126, 0.0698990524622444]}]', cost: 23.170659,
  lower_bound: 21.614731, bound_method: 'the larger of the least f-value left open by A* after 200000
    expansions and: each box moved once (2 handling + distance to its outline / v_max), home to the nearest
    box, the least start-to-outline distance per later empty leg', proven: false, solver: A* (stopped
    after 30 expansions) from the phase+hungarian+2opt plan, seconds: 4.5869}
table: [0.0, 0.0, 1.2, 0.8]
box_size: 0.04
boxes:
  red_1:
    color: red
    position: [0.372, 0.415]
  red_2:
    color: red
    position: [0.853, 0.418]
  red_3:
    color: red
    position: [0.457, 0.663]
  red_4:
    color: red
    position: [0.539, 0.615]
  red_5:
    color: red
    position: [1.154, 0.233]
  blue_1:
    color: blue
    position: [1.17, 0.736]
  blue_2:
    color: blue
    position: [0.085, 0.406]
  blue_3:
    color: blue
    position: [0.881, 0.605]
  blue_4:
    color: blue
    position: [0.716, 0.251]
  blue_5:
    color: blue
    position: [0.207, 0.176]
  blue_6:
    color: blue
    position: [0.937, 0.279]
  green_1:
    color: green
    position: [0.957, 0.361]
  green_2:
    color: green
    position: [0.028, 0.523]
  green_3:
    color: green
    position: [0.556, 0.124]
  green_4:
    color: green
    position: [0.563, 0.546]
  green_5:
    color: green
    position: [0.258, 0.172]
  green_6:
    color: green
    position: [0.449, 0.047]
  yellow_1:
    color: yellow
    position: [0.983, 0.022]
  yellow_2:
    color: yellow
    position: [0.39, 0.519]
  yellow_3:
    color: yellow
    position: [0.66, 0.42]
  yellow_4:
    color: yellow
    position: [0.988, 0.457]
bowls:
  bowl_1:
    center: [0.734, 0.488]
    radius: 0.059
  bowl_2:
    center: [0.255, 0.39]
    radius: 0.068
  bowl_3:
    center: [0.904, 0.21]
    radius: 0.042
  bowl_4:
    center: [1.076, 0.691]
    radius: 0.061
shapes:
- type: circle
  color: red
  center: [0.773, 0.346]
  radius: 0.08
- type: polygon
  color: blue
  vertices:
  - [0.544, 0.062]
  - [0.566, 0.34]
  - [0.314, 0.22]
- type: polygon
  color: green
  vertices:
  - [0.401, 0.405]
  - [0.592, 0.432]
  - [0.565, 0.623]
  - [0.374, 0.596]
- type: line
  color: yellow
  start: [0.291, 0.62]
  end: [0.045, 0.412]
arm:
  home: [0.6, 0.0]
  v_max: 1.0
  handle_time: 0.25
t_max: 27.9
phases: 5
on_shape_tolerance: 0.004
spacing_band: [0.801, 1.199]
