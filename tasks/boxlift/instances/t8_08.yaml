task: boxlift
id: t8_08
tier: 8
seed: 820259
reference: {answer: 'Step 1: [(294, [0, 1, 5]), (269, [2, 3]), (37, [4])]

    Step 2: [(251, [1, 2]), (249, [0, 3]), (153, [4, 5])]

    Step 3: [(208, [0, 1]), (202, [2, 4]), (202, [3, 5])]

    Step 4: [(201, [0, 1]), (184, [2, 4]), (135, [3]), (78, [5])]

    Step 5: [(115, [2]), (110, [3]), (88, [0])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.035}
boxes: [88, 251, 135, 249, 202, 202, 110, 115, 208, 294, 153, 184, 201, 37, 269, 78]
lifters: [106, 108, 144, 147, 77, 82]
step_budget: 6
