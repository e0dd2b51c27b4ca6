task: boxlift
id: t4_08
tier: 4
seed: 420259
reference: {answer: 'Step 1: [(399, [0, 1, 4]), (262, [2, 3, 5])]

    Step 2: [(348, [1, 2, 3, 5]), (318, [0, 4])]

    Step 3: [(341, [2, 4, 5]), (306, [0, 1, 3])]

    Step 4: [(295, [3, 4]), (278, [0, 1, 2]), (67, [5])]

    Step 5: [(272, [4, 5]), (216, [0, 3]), (128, [1, 2])]

    Step 6: [(200, [3, 5]), (193, [0, 2]), (170, [4]), (66, [1])]

    Step 7: [(156, [2, 5]), (55, [1]), (54, [3]), (53, [0])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.036}
boxes: [66, 128, 295, 278, 306, 55, 193, 53, 272, 399, 156, 200, 318, 262, 67, 54, 341, 170, 348, 216]
lifters: [130, 83, 67, 114, 188, 90]
step_budget: 8
