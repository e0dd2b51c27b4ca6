task: boxlift
id: t1_07
tier: 1
seed: 120258
reference: {answer: 'Step 1: [(99, [0, 1]), (74, [2])]

    Step 2: [(87, [0, 1]), (69, [2])]

    Step 3: [(69, [0, 1]), (68, [2])]

    Step 4: [(68, [0, 1]), (35, [2])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.015}
boxes: [69, 99, 68, 87, 68, 74, 35, 69]
lifters: [58, 72, 78]
step_budget: 4
