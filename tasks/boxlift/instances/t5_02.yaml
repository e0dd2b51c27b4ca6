task: boxlift
id: t5_02
tier: 5
seed: 520253
reference: {answer: 'Step 1: [(389, [0, 1, 2]), (221, [3, 4, 5])]

    Step 2: [(374, [0, 1, 2]), (216, [3, 4, 5])]

    Step 3: [(369, [0, 1]), (340, [2, 3, 4, 5])]

    Step 4: [(334, [0, 1]), (328, [2, 3, 4, 5])]

    Step 5: [(309, [0, 1]), (300, [2, 3, 4, 5])]

    Step 6: [(294, [0, 1]), (285, [2, 3, 4, 5])]

    Step 7: [(255, [0, 1]), (249, [2, 3, 4]), (65, [5])]

    Step 8: [(181, [0]), (166, [1]), (165, [2, 3]), (145, [4, 5])]

    Step 9: [(135, [0]), (127, [1]), (96, [2]), (61, [3]), (52, [4])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.019}
boxes: [255, 145, 285, 249, 181, 300, 216, 369, 389, 294, 165, 65, 374, 221, 52, 61, 135, 334, 127, 96,
  328, 340, 166, 309]
lifters: [193, 179, 115, 86, 78, 83]
step_budget: 9
