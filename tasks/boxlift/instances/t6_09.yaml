task: boxlift
id: t6_09
tier: 6
seed: 620260
reference: {answer: 'Step 1: [(94, [2, 3]), (92, [0, 1])]

    Step 2: [(81, [0, 2]), (67, [1]), (40, [3])]

    Step 3: [(58, [1]), (54, [0, 2]), (16, [3])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.003}
boxes: [81, 16, 92, 58, 94, 67, 54, 40]
lifters: [49, 67, 43, 53]
step_budget: 4
