task: path_racecars
id: t2_03
tier: 2
seed: 5300005
reference: {answer: "{\n  \"car_1\": [[1, 2.46, 0], [8.0558935, 3.7044402, 3.5823967], [8.06028, 3.7052138,\
    \ 3.5846238], [8.0690949, 3.7065, 3.5890779], [8.0779441, 3.7075238, 3.5935321], [8.0868199, 3.7082845,\
    \ 3.5979862], [8.0912671, 3.708533, 3.6002133], [18.5, 4.29, 8.8126941]]\n}", cost: 8.812694140082334,
  lower_bound: 8.812692178, bound_method: 'max over robots of the exact shortest path of the disk among
    the obstacles (tangent graph with circular arcs, margin and goal widened by the validator''s 1e-6
    m slack) over v_max', proven: true, solver: exact, seconds: 0.055}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.01
robots:
  car_1:
    start: [1.0, 2.46]
    goal: [18.5, 4.29, 19.5, 5.79]
    radius: 0.3
obstacles:
  obstacle_1:
  - [8.108, 3.409]
  - [7.713, 1.874]
  - [9.239, 2.299]
  obstacle_2:
  - [5.949, 5.953]
  - [6.313, 5.178]
  - [7.163, 5.285]
  - [7.324, 6.126]
  - [6.574, 6.539]
  obstacle_3:
  - [8.664, 9.417]
  - [7.458, 8.976]
  - [7.504, 7.693]
  - [8.739, 7.341]
  - [9.455, 8.406]
  obstacle_4:
  - [12.476, 1.445]
  - [12.265, 3.282]
  - [11.545, 3.199]
  - [11.757, 1.362]
  obstacle_5:
  - [12.477, 7.016]
  - [11.54, 5.969]
  - [12.247, 4.755]
  - [13.62, 5.051]
  - [13.763, 6.449]
clearance: 0.0
separation: 0.6
