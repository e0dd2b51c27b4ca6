task: boxlift
id: t8_07
tier: 8
seed: 820258
reference: {answer: 'Step 1: [(293, [4, 5]), (287, [1, 2, 3]), (67, [0])]

    Step 2: [(249, [0, 2, 4]), (206, [1, 5]), (157, [3])]

    Step 3: [(145, [4]), (142, [5]), (119, [1, 2]), (111, [3]), (60, [0])]

    Step 4: [(103, [0, 2]), (100, [4]), (94, [5]), (80, [1]), (32, [3])]', cost: 4.0, lower_bound: 4.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.022}
boxes: [142, 80, 67, 103, 206, 145, 293, 94, 32, 249, 157, 119, 111, 287, 100, 60]
lifters: [76, 87, 41, 159, 151, 152]
step_budget: 5
