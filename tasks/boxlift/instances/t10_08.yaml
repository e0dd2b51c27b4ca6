task: boxlift
id: t10_08
tier: 10
seed: 1020259
reference: {answer: 'Step 1: [(394, [3, 4, 5]), (387, [0, 2, 6])]

    Step 2: [(376, [1, 2, 6]), (340, [0, 3, 4]), (91, [5])]

    Step 3: [(333, [1, 5, 6]), (326, [2, 3]), (196, [0, 4])]

    Step 4: [(311, [2, 6]), (265, [0, 1, 4]), (264, [3, 5])]

    Step 5: [(263, [5, 6]), (248, [1, 3]), (229, [0, 2]), (91, [4])]

    Step 6: [(213, [4, 5]), (209, [1, 2]), (186, [0, 6]), (181, [3])]

    Step 7: [(175, [1, 5]), (146, [2]), (121, [6]), (117, [3]), (76, [0])]', cost: 7.0, lower_bound: 7.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.076}
boxes: [263, 76, 264, 175, 117, 248, 209, 311, 394, 91, 387, 186, 121, 146, 333, 265, 340, 213, 196, 326,
  91, 229, 376, 181]
lifters: [98, 67, 153, 182, 104, 109, 158]
step_budget: 8
