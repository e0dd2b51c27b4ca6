task: path_racecars
id: t1_19
tier: 1
seed: 5200032
reference: {answer: "{\n  \"car_1\": [[1, 4.79, 0], [9.5816579, 3.8502171, 4.3164814], [9.5852867, 3.8498197,\
    \ 4.3183066], [9.5925227, 3.8488486, 4.321957], [9.5997329, 3.8477017, 4.3256075], [9.603323, 3.8470407,\
    \ 4.3274327], [11.064323, 3.5780407, 5.0702116], [11.0687794, 3.5772202, 5.0724772], [11.0732089,\
    \ 3.5762655, 5.0747428], [11.0772527, 3.5753939, 5.0768111], [11.0812709, 3.5744111, 5.0788795], [18.5,\
    \ 1.76, 8.8975713]]\n}", cost: 8.897571376069742, lower_bound: 8.897569487, bound_method: 'max over
    robots of the exact shortest path of the disk among the obstacles (tangent graph with circular arcs,
    margin and goal widened by the validator''s 1e-6 m slack) over v_max', proven: true, solver: exact,
  seconds: 0.033}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.12
robots:
  car_1:
    start: [1.0, 4.79]
    goal: [18.5, 0.26, 19.5, 1.76]
    radius: 0.3
obstacles:
  obstacle_1:
  - [13.963, 7.672]
  - [13.192, 7.226]
  - [13.377, 6.354]
  - [14.263, 6.261]
  - [14.625, 7.076]
  obstacle_2:
  - [9.549, 3.552]
  - [10.047, 2.153]
  - [11.01, 3.283]
  obstacle_3:
  - [9.521, 7.306]
  - [10.609, 6.351]
  - [10.892, 7.77]
clearance: 0.0
separation: 0.6
