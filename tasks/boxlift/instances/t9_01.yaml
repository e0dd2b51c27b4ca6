task: boxlift
id: t9_01
tier: 9
seed: 920252
reference: {answer: 'Step 1: [(290, [0, 1, 2]), (265, [3, 4]), (215, [5, 6])]

    Step 2: [(324, [1, 5]), (273, [2, 4, 6]), (165, [0, 3])]

    Step 3: [(316, [1, 5]), (183, [0, 2, 6]), (160, [4]), (99, [3])]

    Step 4: [(343, [0, 2, 4, 6]), (316, [1, 5]), (90, [3])]

    Step 5: [(220, [1, 2]), (195, [0, 5]), (173, [3, 6]), (161, [4])]

    Step 6: [(375, [1, 5, 6]), (272, [3, 4]), (73, [0, 2])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 2.406}
boxes: [272, 160, 375, 90, 273, 215, 220, 73, 183, 161, 99, 290, 324, 173, 343, 316, 165, 316, 265, 195]
lifters: [59, 178, 57, 110, 162, 148, 72]
step_budget: 8
