task: boxlift
id: t1_06
tier: 1
seed: 120257
reference: {answer: 'Step 1: [(93, [0, 1]), (29, [2])]

    Step 2: [(85, [0, 1]), (28, [2])]

    Step 3: [(68, [0, 1]), (19, [2])]

    Step 4: [(56, [0, 1]), (14, [2])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.016}
boxes: [19, 56, 28, 68, 85, 29, 14, 93]
lifters: [48, 64, 54]
step_budget: 4
