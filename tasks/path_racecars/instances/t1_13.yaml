task: path_racecars
id: t1_13
tier: 1
seed: 5200020
reference: {answer: "{\n  \"car_1\": [[1, 5.53, 0], [11.7944035, 4.8303719, 5.4085263], [11.797439, 4.8301751,\
    \ 5.4100472], [11.8035009, 4.8296586, 5.4130891], [11.809551, 4.8290193, 5.416131], [11.8155869, 4.8282574,\
    \ 5.4191729], [11.8216061, 4.8273733, 5.4222148], [11.8246061, 4.8268703, 5.4237358], [11.8248983,\
    \ 4.8268213, 5.4238839], [11.8251903, 4.8267718, 5.424032], [13.2571903, 4.5837718, 6.1502677], [13.2613977,\
    \ 4.5830578, 6.1524014], [13.265583, 4.5822245, 6.1545352], [18.5, 3.54, 8.8231187]]\n}", cost: 8.82311877876176,
  lower_bound: 8.823117283, bound_method: 'max over robots of the exact shortest path of the disk among
    the obstacles (tangent graph with circular arcs, margin and goal widened by the validator''s 1e-6
    m slack) over v_max', proven: true, solver: exact, seconds: 0.037}
workspace: [0.0, 0.0, 20.0, 10.0]
v_max: 2.0
t_max: 11.02
robots:
  car_1:
    start: [1.0, 5.53]
    goal: [18.5, 2.04, 19.5, 3.54]
    radius: 0.3
obstacles:
  obstacle_1:
  - [11.775, 4.531]
  - [12.28, 3.17]
  - [13.207, 4.288]
  obstacle_2:
  - [10.307, 7.05]
  - [9.383, 7.891]
  - [8.298, 7.272]
  - [8.552, 6.049]
  - [9.793, 5.912]
  obstacle_3:
  - [7.776, 4.598]
  - [6.377, 4.114]
  - [7.496, 3.144]
clearance: 0.0
separation: 0.6
