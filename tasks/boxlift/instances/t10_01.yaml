task: boxlift
id: t10_01
tier: 10
seed: 1020252
reference: {answer: 'Step 1: [(131, [1]), (348, [0, 4, 5]), (318, [2, 3, 6])]

    Step 2: [(352, [0, 4, 5]), (382, [1, 2, 3]), (93, [6])]

    Step 3: [(99, [5]), (369, [2, 4, 6]), (344, [0, 1, 3])]

    Step 4: [(273, [4, 6]), (214, [2, 5]), (326, [0, 1, 3])]

    Step 5: [(49, [0]), (374, [2, 4, 6]), (388, [1, 3, 5])]

    Step 6: [(329, [1, 4]), (312, [2, 5, 6]), (180, [0, 3])]

    Step 7: [(302, [3, 4]), (253, [0, 5, 6]), (244, [1, 2])]

    Step 8: [(268, [2, 5, 6]), (288, [3, 4]), (202, [0, 1])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 64.389}
boxes: [49, 273, 131, 302, 329, 352, 312, 268, 382, 93, 348, 214, 318, 253, 99, 326, 369, 344, 244, 374,
  288, 202, 180, 388]
lifters: [63, 159, 103, 125, 177, 112, 97]
step_budget: 10
