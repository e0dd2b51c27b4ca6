task: boxlift
id: t9_03
tier: 9
seed: 920254
reference: {answer: 'Step 1: [(398, [0, 1, 3, 4]), (303, [2, 5, 6])]

    Step 2: [(396, [0, 3, 5, 6]), (292, [1, 2, 4])]

    Step 3: [(372, [0, 2, 4, 6]), (339, [1, 3, 5])]

    Step 4: [(366, [0, 3, 4, 6]), (327, [1, 2, 5])]

    Step 5: [(363, [0, 3, 4, 6]), (270, [1, 2, 5])]

    Step 6: [(358, [0, 3, 4, 6]), (231, [2, 5]), (58, [1])]

    Step 7: [(204, [0, 3]), (197, [1, 2]), (188, [5, 6]), (110, [4])]

    Step 8: [(149, [0, 1]), (100, [4]), (47, [6])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.055}
boxes: [303, 366, 292, 149, 231, 100, 204, 197, 58, 339, 47, 398, 372, 327, 188, 358, 396, 270, 110, 363]
lifters: [74, 82, 132, 131, 111, 137, 55]
step_budget: 9
