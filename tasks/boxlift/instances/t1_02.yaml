task: boxlift
id: t1_02
tier: 1
seed: 120253
reference: {answer: 'Step 1: [(86, [0, 1]), (25, [2])]

    Step 2: [(80, [0, 1]), (22, [2])]

    Step 3: [(78, [0, 1]), (16, [2])]

    Step 4: [(51, [0]), (14, [1])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.002}
boxes: [14, 16, 51, 25, 86, 78, 22, 80]
lifters: [55, 46, 41]
step_budget: 4
