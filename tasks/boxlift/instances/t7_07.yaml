task: boxlift
id: t7_07
tier: 7
seed: 720258
reference: {answer: 'Step 1: [(182, [0, 2, 3]), (167, [1, 4])]

    Step 2: [(158, [1, 2]), (154, [0, 4]), (28, [3])]

    Step 3: [(134, [0, 3]), (114, [1]), (86, [2, 4])]

    Step 4: [(85, [3, 4]), (71, [0]), (56, [1]), (24, [2])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.02}
boxes: [24, 85, 71, 134, 167, 182, 154, 86, 28, 56, 158, 114]
lifters: [110, 117, 41, 31, 57]
step_budget: 5
