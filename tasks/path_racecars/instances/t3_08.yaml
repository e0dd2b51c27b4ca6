task: path_racecars
id: t3_08
tier: 3
seed: 5400009
reference: {answer: "{\n  \"car_1\": [[1, 5.5, 0], [1, 5.5, 0.4], [18.5, 6.73, 9.1716]],\n  \"car_2\"\
    : [[1, 7.03, 0], [9.6456, 4.9058, 4.4514], [12.589, 4.1487, 5.9711], [18.5, 2.73, 9.0106]]\n}", cost: 9.1716,
  lower_bound: 9.010273, bound_method: max over robots of the shortest path among inscribed inflated obstacles
    (walls and other robots ignored) divided by v_max, proven: false, solver: visibility, seconds: 0.22}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 12.0
robots:
  car_1:
    start: [1.0, 5.5]
    goal: [18.5, 6.73, 19.5, 8.23]
    radius: 0.3
  car_2:
    start: [1.0, 7.03]
    goal: [18.5, 1.23, 19.5, 2.73]
    radius: 0.3
obstacles:
  obstacle_1:
  - [12.291, 7.449]
  - [11.548, 8.599]
  - [10.839, 8.141]
  - [11.582, 6.991]
  obstacle_2:
  - [5.995, 3.361]
  - [6.94, 4.101]
  - [6.624, 4.505]
  - [5.678, 3.764]
  obstacle_3:
  - [10.144, 2.721]
  - [9.559, 4.615]
  - [8.665, 4.339]
  - [9.25, 2.445]
  obstacle_4:
  - [5.49, 8.745]
  - [5.506, 7.979]
  - [6.239, 7.757]
  - [6.677, 8.386]
  - [6.214, 8.997]
  obstacle_5:
  - [13.188, 5.64]
  - [12.497, 5.225]
  - [12.678, 4.439]
  - [13.481, 4.368]
  - [13.797, 5.11]
clearance: 0.0
separation: 0.6
