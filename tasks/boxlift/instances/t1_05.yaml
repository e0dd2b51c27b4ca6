task: boxlift
id: t1_05
tier: 1
seed: 120256
reference: {answer: 'Step 1: [(96, [0, 1]), (52, [2])]

    Step 2: [(44, [0]), (35, [1]), (30, [2])]

    Step 3: [(29, [0]), (15, [1]), (10, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.015}
boxes: [10, 35, 44, 15, 96, 29, 52, 30]
lifters: [73, 49, 53]
step_budget: 3
