task: boxlift
id: t3_01
tier: 3
seed: 320252
reference: {answer: 'Step 1: [(292, [0, 1]), (222, [2, 3, 4])]

    Step 2: [(268, [0, 1]), (209, [2, 3, 4])]

    Step 3: [(247, [0, 1]), (200, [2, 3, 4])]

    Step 4: [(241, [0, 1]), (175, [2, 3, 4])]

    Step 5: [(128, [0]), (122, [1]), (77, [2]), (75, [3, 4])]

    Step 6: [(70, [0]), (48, [1]), (36, [2]), (34, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.017}
boxes: [128, 268, 34, 75, 292, 175, 209, 247, 70, 200, 241, 77, 222, 48, 122, 36]
lifters: [153, 152, 87, 56, 79]
step_budget: 6
