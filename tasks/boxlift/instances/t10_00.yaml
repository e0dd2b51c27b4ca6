task: boxlift
id: t10_00
tier: 10
seed: 1020251
reference: {answer: 'Step 1: [(305, [2, 4]), (300, [0, 3]), (232, [5, 6]), (108, [1])]

    Step 2: [(343, [1, 2, 5]), (304, [0, 6]), (276, [3, 4])]

    Step 3: [(323, [3, 6]), (212, [1, 4]), (188, [0, 5]), (183, [2])]

    Step 4: [(340, [1, 2, 5]), (299, [4, 6]), (136, [3]), (131, [0])]

    Step 5: [(359, [2, 4, 5]), (287, [0, 3]), (165, [6]), (79, [1])]

    Step 6: [(355, [2, 6]), (199, [0, 5]), (105, [1]), (102, [4]), (94, [3])]', cost: 6.0, lower_bound: 6.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 4.897}
boxes: [355, 305, 165, 340, 299, 359, 276, 183, 79, 232, 323, 94, 108, 287, 136, 304, 188, 105, 300, 199,
  131, 212, 343, 102]
lifters: [147, 113, 184, 155, 123, 52, 183]
step_budget: 8
