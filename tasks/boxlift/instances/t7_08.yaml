task: boxlift
id: t7_08
tier: 7
seed: 720259
reference: {answer: 'Step 1: [(137, [0, 4]), (116, [1, 2]), (49, [3])]

    Step 2: [(113, [1, 2]), (112, [0, 4]), (48, [3])]

    Step 3: [(106, [0, 3]), (103, [4]), (90, [1, 2])]

    Step 4: [(85, [0, 2]), (33, [1]), (30, [3])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.023}
boxes: [103, 106, 30, 112, 85, 137, 49, 116, 113, 33, 90, 48]
lifters: [42, 63, 62, 64, 105]
step_budget: 5
