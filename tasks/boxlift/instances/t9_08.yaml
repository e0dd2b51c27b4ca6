task: boxlift
id: t9_08
tier: 9
seed: 920259
reference: {answer: 'Step 1: [(286, [1, 2, 4]), (249, [3, 6]), (181, [0, 5])]

    Step 2: [(374, [2, 3, 6]), (342, [0, 1, 4, 5])]

    Step 3: [(263, [1, 2, 5]), (223, [3, 6]), (195, [0, 4])]

    Step 4: [(309, [2, 3, 4]), (141, [6]), (101, [5]), (75, [0]), (54, [1])]

    Step 5: [(298, [0, 3, 4]), (168, [1, 2]), (139, [6]), (71, [5])]

    Step 6: [(382, [2, 4, 6]), (196, [3, 5]), (67, [0])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 25.387}
boxes: [54, 298, 181, 263, 139, 75, 101, 67, 286, 196, 71, 374, 223, 382, 249, 309, 141, 195, 342, 168]
lifters: [78, 56, 113, 104, 117, 103, 157]
step_budget: 8
