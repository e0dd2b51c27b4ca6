task: boxlift
id: t6_07
tier: 6
seed: 620258
reference: {answer: 'Step 1: [(65, [1]), (46, [0]), (45, [3]), (37, [2])]

    Step 2: [(36, [2]), (22, [3]), (20, [1]), (18, [0])]', cost: 2.0, lower_bound: 2.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.009}
boxes: [65, 46, 45, 37, 18, 22, 36, 20]
lifters: [79, 71, 42, 45]
step_budget: 3
