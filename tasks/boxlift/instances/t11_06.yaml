task: boxlift
id: t11_06
tier: 11
seed: 1120257
reference: {answer: 'Step 1: [(385, [0, 1, 3]), (323, [4, 5]), (54, [2])]

    Step 2: [(305, [0, 2, 3]), (303, [1, 5]), (176, [4])]

    Step 3: [(272, [1, 2, 3]), (258, [0, 5]), (160, [4])]

    Step 4: [(250, [2, 5]), (247, [0, 1]), (211, [3, 4])]

    Step 5: [(246, [1, 2]), (244, [0, 5]), (193, [3, 4])]

    Step 6: [(242, [1, 2]), (239, [0, 5]), (189, [3, 4])]

    Step 7: [(153, [1]), (147, [5]), (144, [0]), (141, [4]), (129, [2, 3])]

    Step 8: [(137, [1]), (126, [2, 3]), (124, [5]), (54, [0]), (42, [4])]', cost: 8.0, lower_bound: 8.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.028}
boxes: [242, 258, 176, 247, 54, 323, 160, 239, 303, 147, 250, 272, 144, 385, 153, 126, 305, 141, 54, 129,
  137, 246, 124, 42, 244, 193, 211, 189]
lifters: [173, 166, 83, 50, 183, 168]
step_budget: 9
