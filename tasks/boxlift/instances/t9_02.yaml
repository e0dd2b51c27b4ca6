task: boxlift
id: t9_02
tier: 9
seed: 920253
reference: {answer: 'Step 1: [(375, [0, 3, 4]), (292, [2, 6]), (249, [1, 5])]

    Step 2: [(223, [0, 4]), (214, [3, 6]), (194, [5]), (175, [2]), (172, [1])]

    Step 3: [(171, [2]), (159, [0]), (140, [3]), (124, [6]), (113, [1]), (99, [5]), (53, [4])]

    Step 4: [(98, [3]), (79, [6]), (78, [0]), (73, [2]), (40, [4])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.049}
boxes: [98, 99, 124, 159, 53, 171, 375, 140, 40, 223, 113, 249, 73, 79, 292, 172, 214, 194, 175, 78]
lifters: [167, 191, 190, 144, 64, 197, 156]
step_budget: 5
