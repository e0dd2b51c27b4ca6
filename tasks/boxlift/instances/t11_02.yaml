task: boxlift
id: t11_02
tier: 11
seed: 1120253
reference: {answer: 'Step 1: [(373, [0, 2, 5]), (342, [1, 3, 4])]

    Step 2: [(326, [1, 3, 5]), (323, [0, 4]), (67, [2])]

    Step 3: [(313, [1, 3, 5]), (307, [0, 4]), (62, [2])]

    Step 4: [(273, [1, 2, 3]), (271, [4, 5]), (173, [0])]

    Step 5: [(264, [3, 4]), (242, [0, 2]), (222, [1, 5])]

    Step 6: [(239, [2, 4]), (237, [0, 1]), (219, [3, 5])]

    Step 7: [(231, [2, 4]), (208, [1, 5]), (207, [0, 3])]

    Step 8: [(185, [2, 5]), (185, [1, 3]), (144, [4]), (135, [0])]

    Step 9: [(123, [5]), (117, [4]), (111, [1, 2]), (45, [3])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.041}
boxes: [231, 45, 264, 242, 62, 326, 123, 207, 271, 313, 307, 185, 135, 208, 373, 323, 185, 342, 173, 144,
  239, 117, 222, 273, 237, 219, 67, 111]
lifters: [180, 99, 75, 103, 164, 126]
step_budget: 11
