task: boxlift
id: t10_03
tier: 10
seed: 1020254
reference: {answer: 'Step 1: [(397, [0, 1, 2]), (377, [3, 4, 5]), (181, [6])]

    Step 2: [(375, [0, 1, 2]), (350, [3, 4]), (276, [5, 6])]

    Step 3: [(264, [0, 1]), (235, [2, 3]), (222, [4, 5]), (175, [6])]

    Step 4: [(216, [0, 1]), (201, [2, 3]), (189, [4, 5]), (166, [6])]

    Step 5: [(153, [0]), (137, [1]), (137, [2, 3]), (122, [4]), (108, [5]), (77, [6])]

    Step 6: [(74, [0]), (66, [1]), (52, [2]), (42, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.035}
boxes: [235, 397, 122, 175, 375, 74, 137, 222, 137, 108, 77, 153, 276, 264, 42, 189, 181, 52, 377, 350,
  66, 201, 216, 166]
lifters: [172, 189, 126, 179, 187, 113, 187]
step_budget: 6
