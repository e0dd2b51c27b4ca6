task: boxlift
id: t9_06
tier: 9
seed: 920257
reference: {answer: 'Step 1: [(366, [4, 5, 6]), (311, [0, 1, 2, 3])]

    Step 2: [(339, [0, 3, 6]), (300, [1, 2, 4, 5])]

    Step 3: [(249, [3, 6]), (242, [2, 4, 5]), (180, [0, 1])]

    Step 4: [(239, [4, 6]), (230, [1, 2, 3]), (212, [0, 5])]

    Step 5: [(206, [3, 5]), (204, [0, 2, 4]), (198, [1, 6])]

    Step 6: [(158, [0, 4]), (129, [5]), (129, [2, 3]), (114, [6]), (40, [1])]

    Step 7: [(110, [2, 4]), (105, [5])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.044}
boxes: [158, 40, 180, 204, 230, 311, 300, 242, 110, 105, 198, 129, 206, 114, 129, 339, 249, 239, 212,
  366]
lifters: [92, 94, 54, 82, 69, 131, 170]
step_budget: 8
