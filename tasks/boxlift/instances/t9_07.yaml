task: boxlift
id: t9_07
tier: 9
seed: 920258
reference: {answer: 'Step 1: [(388, [2, 4, 5, 6]), (312, [0, 1, 3])]

    Step 2: [(384, [2, 3, 4, 5]), (271, [0, 1, 6])]

    Step 3: [(341, [2, 3, 6]), (262, [0, 1, 5]), (66, [4])]

    Step 4: [(252, [0, 6]), (241, [1, 2, 5]), (195, [3, 4])]

    Step 5: [(231, [1, 4, 5]), (209, [2, 3]), (189, [0, 6])]

    Step 6: [(155, [1, 2]), (141, [4, 5]), (140, [3, 6]), (93, [0])]

    Step 7: [(139, [1, 5]), (56, [4]), (50, [2])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.073}
boxes: [209, 384, 271, 141, 341, 56, 231, 50, 155, 262, 312, 140, 388, 252, 189, 241, 195, 93, 66, 139]
lifters: [129, 67, 95, 119, 87, 86, 127]
step_budget: 8
