task: boxlift
id: t6_00
tier: 6
seed: 620251
reference: {answer: 'Step 1: [(99, [0, 1]), (89, [2, 3])]

    Step 2: [(89, [0, 1]), (68, [2]), (48, [3])]

    Step 3: [(18, [0]), (17, [1]), (13, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.009}
boxes: [48, 18, 89, 99, 89, 68, 13, 17]
lifters: [57, 50, 68, 59]
step_budget: 3
