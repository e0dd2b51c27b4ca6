task: boxlift
id: t5_00
tier: 5
seed: 520251
reference: {answer: 'Step 1: [(387, [0, 2, 3]), (238, [1, 5]), (53, [4])]

    Step 2: [(385, [2, 3, 4]), (239, [1, 5]), (47, [0])]

    Step 3: [(388, [1, 2, 3]), (283, [0, 4, 5])]

    Step 4: [(352, [3, 5]), (203, [1, 2]), (97, [0, 4])]

    Step 5: [(352, [3, 5]), (202, [0, 2]), (41, [4]), (41, [1])]

    Step 6: [(208, [4, 5]), (206, [0, 2]), (188, [1, 3])]

    Step 7: [(307, [0, 1, 3, 4]), (168, [5]), (115, [2])]

    Step 8: [(375, [0, 2, 5]), (122, [3]), (84, [1, 4])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 3.473}
boxes: [203, 375, 239, 387, 283, 41, 385, 122, 97, 41, 47, 352, 115, 352, 208, 84, 202, 168, 53, 188,
  307, 206, 388, 238]
lifters: [51, 55, 166, 174, 53, 184]
step_budget: 11
