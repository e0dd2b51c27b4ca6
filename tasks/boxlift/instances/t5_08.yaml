task: boxlift
id: t5_08
tier: 5
seed: 520259
reference: {answer: 'Step 1: [(381, [1, 2, 3, 4]), (226, [0, 5])]

    Step 2: [(327, [1, 2, 3]), (260, [0, 4, 5])]

    Step 3: [(321, [1, 2, 4, 5]), (254, [0, 3])]

    Step 4: [(248, [1, 2, 4]), (232, [0, 3]), (51, [5])]

    Step 5: [(226, [0, 5]), (179, [1, 2]), (179, [3, 4])]

    Step 6: [(145, [0]), (143, [1, 2]), (142, [3, 4]), (49, [5])]

    Step 7: [(140, [3]), (139, [0]), (136, [4, 5]), (110, [2]), (48, [1])]

    Step 8: [(91, [1, 4]), (79, [2]), (75, [3])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.136}
boxes: [79, 381, 248, 179, 321, 75, 143, 226, 49, 139, 136, 226, 110, 260, 145, 327, 51, 179, 91, 48,
  232, 140, 142, 254]
lifters: [157, 54, 133, 141, 63, 74]
step_budget: 9
