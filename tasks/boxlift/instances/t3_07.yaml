task: boxlift
id: t3_07
tier: 3
seed: 320258
reference: {answer: 'Step 1: [(278, [0, 1, 2]), (176, [3, 4])]

    Step 2: [(183, [3, 4]), (155, [1]), (111, [0, 2])]

    Step 3: [(223, [0, 1]), (177, [3, 4]), (49, [2])]

    Step 4: [(293, [0, 2, 3, 4]), (137, [1])]

    Step 5: [(295, [1, 2, 3]), (79, [4]), (56, [0])]

    Step 6: [(203, [1, 4]), (122, [0, 2]), (93, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.597}
boxes: [155, 223, 203, 293, 93, 111, 79, 295, 137, 122, 56, 177, 49, 176, 278, 183]
lifters: [70, 155, 54, 104, 86]
step_budget: 8
