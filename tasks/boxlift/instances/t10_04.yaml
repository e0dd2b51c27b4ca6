task: boxlift
id: t10_04
tier: 10
seed: 1020255
reference: {answer: 'Step 1: [(396, [2, 3, 6]), (391, [0, 1, 5]), (153, [4])]

    Step 2: [(390, [2, 3, 6]), (373, [0, 1, 5]), (149, [4])]

    Step 3: [(370, [5, 6]), (326, [0, 1, 2]), (269, [3, 4])]

    Step 4: [(319, [0, 5]), (303, [1, 2, 4]), (266, [3, 6])]

    Step 5: [(264, [0, 3]), (259, [2, 5]), (242, [1, 4]), (199, [6])]

    Step 6: [(222, [0, 1]), (142, [5]), (139, [4]), (129, [6]), (124, [2, 3])]

    Step 7: [(115, [0]), (59, [1]), (56, [2])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.085}
boxes: [326, 142, 59, 303, 370, 139, 222, 115, 242, 259, 391, 129, 266, 153, 56, 373, 264, 269, 149, 124,
  390, 199, 396, 319]
lifters: [162, 72, 98, 102, 171, 170, 200]
step_budget: 8
