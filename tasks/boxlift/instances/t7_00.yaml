task: boxlift
id: t7_00
tier: 7
seed: 720251
reference: {answer: 'Step 1: [(188, [0, 1, 2]), (101, [3, 4])]

    Step 2: [(177, [0, 1, 2]), (95, [3, 4])]

    Step 3: [(155, [0, 1]), (139, [2, 3, 4])]

    Step 4: [(129, [0, 1]), (127, [2, 3]), (46, [4])]

    Step 5: [(82, [0]), (30, [1]), (27, [2])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.014}
boxes: [101, 27, 155, 177, 82, 46, 30, 127, 139, 95, 129, 188]
lifters: [82, 93, 68, 63, 63]
step_budget: 5
