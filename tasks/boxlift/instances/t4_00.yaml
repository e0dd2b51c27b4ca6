task: boxlift
id: t4_00
tier: 4
seed: 420251
reference: {answer: 'Step 1: [(395, [0, 1, 2, 3]), (216, [4, 5])]

    Step 2: [(390, [0, 1, 2, 3]), (212, [4, 5])]

    Step 3: [(359, [1, 3, 4]), (207, [0, 2, 5])]

    Step 4: [(352, [2, 3, 4]), (203, [1, 5]), (43, [0])]

    Step 5: [(342, [1, 2, 3]), (172, [4, 5])]

    Step 6: [(316, [0, 3, 4]), (167, [1, 2]), (106, [5])]

    Step 7: [(315, [0, 3, 4]), (166, [1, 2]), (89, [5])]

    Step 8: [(141, [0, 2]), (139, [3]), (68, [1])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.028}
boxes: [141, 68, 203, 167, 89, 342, 166, 395, 216, 359, 390, 315, 316, 207, 212, 106, 43, 352, 139, 172]
lifters: [53, 98, 90, 154, 110, 110]
step_budget: 9
