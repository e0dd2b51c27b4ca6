task: boxlift
id: t7_06
tier: 7
seed: 720257
reference: {answer: 'Step 1: [(200, [0, 2, 3]), (83, [1])]

    Step 2: [(193, [0, 3, 4]), (121, [1, 2])]

    Step 3: [(180, [0, 1, 4]), (138, [2, 3])]

    Step 4: [(176, [2, 3, 4]), (120, [0, 1])]

    Step 5: [(173, [2, 3, 4]), (76, [1]), (59, [0])]

    Step 6: [(68, [2, 4])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.036}
boxes: [138, 83, 121, 193, 68, 200, 180, 59, 173, 120, 76, 176]
lifters: [64, 85, 43, 103, 32]
step_budget: 7
