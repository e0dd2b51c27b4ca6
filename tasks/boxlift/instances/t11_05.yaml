task: boxlift
id: t11_05
tier: 11
seed: 1120256
reference: {answer: 'Step 1: [(304, [2, 4]), (292, [0, 3]), (257, [1, 5])]

    Step 2: [(364, [1, 4, 5]), (309, [2, 3]), (151, [0])]

    Step 3: [(338, [2, 5]), (243, [3, 4]), (117, [0]), (113, [1])]

    Step 4: [(299, [0, 5]), (227, [3, 4]), (179, [2]), (93, [1])]

    Step 5: [(315, [0, 2]), (261, [3, 5]), (111, [1]), (109, [4])]

    Step 6: [(332, [0, 2]), (240, [1, 3]), (223, [4, 5])]

    Step 7: [(324, [2, 3]), (239, [0, 4]), (131, [5]), (101, [1])]

    Step 8: [(383, [1, 3, 5]), (312, [0, 2]), (44, [4])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 20.008}
boxes: [151, 243, 227, 299, 240, 179, 315, 332, 101, 261, 113, 117, 257, 338, 93, 131, 111, 292, 383,
  223, 309, 324, 44, 109, 239, 304, 312, 364]
lifters: [154, 115, 195, 138, 110, 146]
step_budget: 10
