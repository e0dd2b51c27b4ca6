task: boxlift
id: t4_06
tier: 4
seed: 420257
reference: {answer: 'Step 1: [(365, [2, 3, 5]), (322, [0, 1]), (55, [4])]

    Step 2: [(320, [0, 4, 5]), (314, [1, 2]), (85, [3])]

    Step 3: [(306, [1, 4, 5]), (263, [0, 3]), (198, [2])]

    Step 4: [(251, [1, 5]), (247, [0, 4]), (216, [2, 3])]

    Step 5: [(164, [3, 5]), (153, [1]), (147, [0]), (137, [2])]

    Step 6: [(112, [4, 5]), (107, [1]), (92, [0]), (73, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.014}
boxes: [112, 365, 320, 73, 85, 314, 107, 198, 153, 164, 216, 137, 263, 251, 92, 322, 247, 306, 147, 55]
lifters: [190, 169, 198, 86, 59, 82]
step_budget: 7
