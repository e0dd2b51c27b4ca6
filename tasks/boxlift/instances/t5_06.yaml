task: boxlift
id: t5_06
tier: 5
seed: 520257
reference: {answer: 'Step 1: [(393, [0, 2, 3, 4]), (133, [1, 5])]

    Step 2: [(393, [0, 2, 3, 4]), (133, [1, 5])]

    Step 3: [(372, [1, 3, 4, 5]), (137, [0, 2])]

    Step 4: [(329, [0, 1, 4]), (188, [2, 3, 5])]

    Step 5: [(317, [1, 3, 4]), (216, [0, 2, 5])]

    Step 6: [(313, [2, 3, 4]), (215, [0, 1, 5])]

    Step 7: [(295, [3, 4, 5]), (210, [0, 1, 2])]

    Step 8: [(290, [0, 1, 3, 5]), (203, [2, 4])]

    Step 9: [(284, [0, 2, 3, 5]), (242, [1, 4])]

    Step 10: [(276, [1, 2, 3, 5]), (172, [0, 4])]

    Step 11: [(120, [3, 5]), (99, [1, 2]), (56, [0]), (45, [4])]', cost: 11.0, lower_bound: 11.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.029}
boxes: [290, 284, 133, 295, 216, 120, 203, 242, 210, 372, 133, 276, 313, 56, 99, 215, 45, 188, 393, 172,
  393, 317, 329, 137]
lifters: [87, 78, 73, 72, 168, 56]
step_budget: 14
