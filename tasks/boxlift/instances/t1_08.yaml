task: boxlift
id: t1_08
tier: 1
seed: 120259
reference: {answer: 'Step 1: [(100, [1, 2]), (73, [0])]

    Step 2: [(89, [1, 2]), (51, [0])]

    Step 3: [(85, [1, 2]), (47, [0])]

    Step 4: [(82, [1, 2]), (13, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.002}
boxes: [82, 85, 13, 89, 47, 51, 100, 73]
lifters: [77, 51, 57]
step_budget: 5
