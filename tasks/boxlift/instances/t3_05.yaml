task: boxlift
id: t3_05
tier: 3
seed: 320256
reference: {answer: 'Step 1: [(272, [0, 1, 2]), (212, [3, 4])]

    Step 2: [(209, [0, 1, 2]), (200, [3, 4])]

    Step 3: [(167, [0, 1]), (156, [2, 3]), (112, [4])]

    Step 4: [(153, [0, 1]), (133, [2]), (110, [3]), (71, [4])]

    Step 5: [(68, [0]), (67, [1]), (57, [2]), (55, [3]), (37, [4])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.012}
boxes: [68, 112, 110, 37, 57, 153, 67, 272, 200, 212, 71, 209, 156, 55, 167, 133]
lifters: [104, 90, 135, 120, 132]
step_budget: 5
