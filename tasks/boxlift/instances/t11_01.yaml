task: boxlift
id: t11_01
tier: 11
seed: 1120252
reference: {answer: 'Step 1: [(280, [0, 2]), (280, [3, 4]), (185, [5]), (65, [1])]

    Step 2: [(343, [4, 5]), (218, [1, 3]), (158, [2]), (82, [0])]

    Step 3: [(295, [2, 5]), (295, [1, 4]), (207, [0, 3])]

    Step 4: [(265, [1, 2]), (171, [4]), (160, [5]), (116, [0]), (67, [3])]

    Step 5: [(244, [0, 1]), (178, [4]), (144, [2]), (77, [3]), (69, [5])]

    Step 6: [(321, [4, 5]), (221, [1, 2]), (151, [0, 3])]

    Step 7: [(234, [0, 1]), (222, [3, 5]), (126, [2]), (64, [4])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 1.24}
boxes: [321, 218, 295, 69, 67, 126, 343, 280, 65, 116, 222, 234, 244, 221, 280, 64, 178, 151, 295, 82,
  207, 158, 171, 160, 77, 265, 185, 144]
lifters: [121, 154, 169, 96, 190, 187]
step_budget: 9
