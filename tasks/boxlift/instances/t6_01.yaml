task: boxlift
id: t6_01
tier: 6
seed: 620252
reference: {answer: 'Step 1: [(97, [2, 3]), (86, [0, 1])]

    Step 2: [(80, [1, 3]), (79, [0, 2])]

    Step 3: [(79, [1, 3]), (72, [0, 2])]

    Step 4: [(71, [1, 3]), (47, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.016}
boxes: [72, 47, 71, 79, 97, 79, 80, 86]
lifters: [53, 43, 61, 42]
step_budget: 5
