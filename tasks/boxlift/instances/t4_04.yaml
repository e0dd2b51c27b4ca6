task: boxlift
id: t4_04
tier: 4
seed: 420255
reference: {answer: 'Step 1: [(398, [0, 1, 2]), (374, [3, 4, 5])]

    Step 2: [(367, [2, 4]), (349, [0, 3, 5]), (65, [1])]

    Step 3: [(335, [4, 5]), (319, [1, 2, 3]), (103, [0])]

    Step 4: [(301, [0, 2]), (299, [1, 3, 4]), (163, [5])]

    Step 5: [(293, [0, 2]), (273, [1, 3, 4]), (156, [5])]

    Step 6: [(254, [1, 4]), (246, [2, 3]), (225, [0, 5])]

    Step 7: [(218, [3, 4]), (199, [0, 1]), (51, [5])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.051}
boxes: [65, 254, 156, 163, 398, 199, 103, 293, 319, 374, 218, 301, 273, 299, 51, 225, 335, 349, 367, 246]
lifters: [115, 88, 198, 68, 170, 171]
step_budget: 9
