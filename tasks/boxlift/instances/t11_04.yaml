task: boxlift
id: t11_04
tier: 11
seed: 1120255
reference: {answer: 'Step 1: [(394, [2, 3, 5]), (379, [0, 1, 4])]

    Step 2: [(388, [2, 3, 5]), (371, [0, 1, 4])]

    Step 3: [(385, [2, 3, 5]), (362, [0, 1, 4])]

    Step 4: [(384, [2, 3, 5]), (278, [0, 4]), (62, [1])]

    Step 5: [(245, [1, 5]), (231, [2, 3]), (223, [0, 4])]

    Step 6: [(216, [2, 3]), (213, [1, 5]), (213, [0, 4])]

    Step 7: [(205, [0, 1]), (188, [2, 3]), (183, [4, 5])]

    Step 8: [(179, [0, 2]), (134, [3]), (129, [5]), (110, [4]), (55, [1])]

    Step 9: [(89, [1, 2]), (77, [0]), (73, [3]), (46, [5]), (44, [4])]', cost: 9.0, lower_bound: 9.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.034}
boxes: [73, 231, 213, 188, 388, 385, 213, 245, 379, 278, 77, 110, 55, 371, 179, 205, 44, 362, 384, 223,
  216, 62, 134, 183, 129, 394, 89, 46]
lifters: [134, 72, 60, 171, 177, 174]
step_budget: 11
