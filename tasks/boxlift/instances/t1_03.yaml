task: boxlift
id: t1_03
tier: 1
seed: 120254
reference: {answer: 'Step 1: [(95, [0, 1]), (27, [2])]

    Step 2: [(77, [0, 1]), (24, [2])]

    Step 3: [(68, [0, 1]), (12, [2])]

    Step 4: [(58, [0]), (52, [1])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.002}
boxes: [12, 95, 58, 24, 52, 77, 27, 68]
lifters: [60, 57, 41]
step_budget: 4
