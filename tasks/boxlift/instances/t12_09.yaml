task: boxlift
id: t12_09
tier: 12
seed: 1220260
reference: {answer: 'Step 1: [(365, [0, 3, 4]), (351, [1, 2, 5]), (188, [6])]

    Step 2: [(318, [4, 6]), (311, [0, 1, 3]), (288, [2, 5])]

    Step 3: [(304, [3, 6]), (303, [0, 1, 4]), (263, [2, 5])]

    Step 4: [(302, [3, 6]), (258, [0, 4]), (246, [1, 5]), (146, [2])]

    Step 5: [(229, [3, 4]), (226, [0, 1]), (225, [2, 5]), (173, [6])]

    Step 6: [(225, [3, 4]), (202, [0, 1]), (172, [6]), (142, [5]), (129, [2])]

    Step 7: [(126, [4]), (101, [3]), (89, [0]), (76, [1]), (70, [5]), (40, [2])]', cost: 7.0, lower_bound: 7.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.029}
boxes: [173, 40, 101, 225, 288, 146, 318, 311, 129, 258, 142, 202, 89, 225, 365, 172, 229, 76, 70, 351,
  126, 304, 226, 246, 302, 263, 188, 303]
lifters: [138, 142, 152, 124, 136, 144, 193]
step_budget: 8
