task: boxlift
id: t3_06
tier: 3
seed: 320257
reference: {answer: 'Step 1: [(283, [0, 2]), (272, [1, 3, 4])]

    Step 2: [(247, [0, 3]), (237, [2, 4]), (67, [1])]

    Step 3: [(228, [0, 4]), (218, [1, 2]), (45, [3])]

    Step 4: [(214, [0, 1]), (214, [2, 4]), (44, [3])]

    Step 5: [(199, [3, 4]), (184, [0, 1]), (134, [2])]

    Step 6: [(174, [1, 3]), (131, [0])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.14}
boxes: [228, 45, 131, 44, 272, 214, 218, 237, 67, 184, 199, 134, 283, 174, 247, 214]
lifters: [142, 73, 153, 115, 89]
step_budget: 7
