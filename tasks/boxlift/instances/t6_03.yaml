task: boxlift
id: t6_03
tier: 6
seed: 620254
reference: {answer: 'Step 1: [(78, [3]), (68, [2]), (62, [1]), (42, [0])]

    Step 2: [(57, [1]), (26, [0]), (20, [2]), (15, [3])]', cost: 2.0, lower_bound: 2.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.008}
boxes: [68, 62, 20, 26, 42, 57, 15, 78]
lifters: [45, 65, 71, 80]
step_budget: 3
