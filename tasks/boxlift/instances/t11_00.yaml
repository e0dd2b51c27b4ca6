task: boxlift
id: t11_00
tier: 11
seed: 1120251
reference: {answer: 'Step 1: [(183, [1, 4]), (312, [2, 5]), (274, [0, 3])]

    Step 2: [(210, [4, 5]), (214, [1, 2]), (264, [0, 3])]

    Step 3: [(272, [3, 4]), (217, [1, 5]), (234, [0, 2])]

    Step 4: [(388, [0, 1, 3]), (89, [4]), (300, [2, 5])]

    Step 5: [(347, [1, 4, 5]), (93, [0]), (313, [2, 3])]

    Step 6: [(363, [1, 3, 4]), (309, [2, 5]), (46, [0])]

    Step 7: [(140, [5]), (231, [3, 4]), (317, [0, 1, 2])]

    Step 8: [(41, [4]), (347, [3, 5]), (120, [2]), (168, [0, 1])]

    Step 9: [(344, [1, 4, 5]), (288, [0, 3]), (155, [2])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 47.872}
boxes: [388, 344, 183, 41, 312, 363, 347, 120, 272, 274, 217, 288, 309, 140, 231, 317, 210, 347, 93, 155,
  89, 46, 300, 234, 168, 214, 264, 313]
lifters: [99, 98, 161, 195, 90, 161]
step_budget: 11
