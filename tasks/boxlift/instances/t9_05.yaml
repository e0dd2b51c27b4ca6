task: boxlift
id: t9_05
tier: 9
seed: 920256
reference: {answer: 'Step 1: [(389, [1, 5, 6]), (388, [0, 2, 4]), (67, [3])]

    Step 2: [(388, [0, 1, 3]), (387, [2, 4, 5]), (57, [6])]

    Step 3: [(355, [4, 5]), (347, [1, 2, 3, 6]), (142, [0])]

    Step 4: [(329, [2, 3, 4]), (292, [0, 1]), (230, [5, 6])]

    Step 5: [(287, [1, 2, 6]), (287, [0, 5]), (256, [3, 4])]

    Step 6: [(241, [3, 5]), (125, [2, 6]), (95, [1]), (55, [0]), (48, [4])]', cost: 6.0, lower_bound: 6.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.041}
boxes: [48, 57, 287, 67, 287, 389, 388, 292, 387, 95, 355, 125, 142, 230, 241, 388, 347, 329, 55, 256]
lifters: [161, 153, 66, 74, 189, 167, 69]
step_budget: 7
