task: boxlift
id: t8_09
tier: 8
seed: 820260
reference: {answer: 'Step 1: [(268, [1, 2, 3]), (257, [0, 4, 5])]

    Step 2: [(224, [0, 2]), (218, [1, 3, 5]), (50, [4])]

    Step 3: [(217, [1, 2]), (172, [0, 3]), (110, [4, 5])]

    Step 4: [(150, [2, 4]), (137, [0]), (131, [1, 3]), (44, [5])]

    Step 5: [(122, [1]), (109, [3, 4]), (97, [0]), (43, [5])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.018}
boxes: [268, 43, 137, 257, 217, 110, 131, 150, 109, 97, 224, 44, 172, 122, 50, 218]
lifters: [139, 123, 96, 49, 68, 51]
step_budget: 6
