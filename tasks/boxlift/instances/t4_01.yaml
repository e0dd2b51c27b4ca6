task: boxlift
id: t4_01
tier: 4
seed: 420252
reference: {answer: 'Step 1: [(351, [0, 1]), (336, [2, 3, 4, 5])]

    Step 2: [(323, [0, 5]), (315, [1, 3, 4]), (53, [2])]

    Step 3: [(311, [0, 3, 4]), (278, [1, 5]), (44, [2])]

    Step 4: [(266, [2, 4, 5]), (260, [0, 3]), (187, [1])]

    Step 5: [(256, [0, 3]), (216, [1, 4]), (195, [2, 5])]

    Step 6: [(164, [0]), (147, [3, 4]), (141, [5]), (141, [1])]

    Step 7: [(122, [3, 4]), (122, [5])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.018}
boxes: [351, 278, 141, 195, 260, 147, 315, 323, 53, 141, 122, 266, 187, 311, 256, 44, 122, 216, 336, 164]
lifters: [168, 193, 57, 95, 55, 157]
step_budget: 8
