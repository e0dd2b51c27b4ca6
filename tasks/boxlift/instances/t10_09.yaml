task: boxlift
id: t10_09
tier: 10
seed: 1020260
reference: {answer: 'Step 1: [(356, [2, 3, 6]), (352, [0, 1, 4]), (103, [5])]

    Step 2: [(347, [2, 4, 5]), (346, [1, 3, 6]), (87, [0])]

    Step 3: [(341, [1, 4, 6]), (336, [0, 5]), (247, [2, 3])]

    Step 4: [(335, [1, 5]), (321, [2, 3, 4]), (266, [0, 6])]

    Step 5: [(304, [1, 3]), (292, [0, 2, 4]), (291, [5, 6])]

    Step 6: [(285, [2, 4, 6]), (280, [1, 3]), (280, [0, 5])]

    Step 7: [(276, [2, 5]), (246, [3, 6]), (208, [1, 4]), (44, [0])]

    Step 8: [(208, [2, 6]), (192, [3, 4])]', cost: 8.0, lower_bound: 8.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.09}
boxes: [246, 280, 280, 352, 208, 208, 103, 292, 347, 44, 346, 276, 87, 247, 291, 266, 321, 285, 335, 356,
  304, 192, 341, 336]
lifters: [159, 156, 99, 152, 75, 179, 112]
step_budget: 9
