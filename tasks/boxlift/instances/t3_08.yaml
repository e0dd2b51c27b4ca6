task: boxlift
id: t3_08
tier: 3
seed: 320259
reference: {answer: 'Step 1: [(299, [0, 3, 4]), (181, [1, 2])]

    Step 2: [(294, [0, 3, 4]), (160, [1, 2])]

    Step 3: [(279, [0, 1, 2]), (199, [3, 4])]

    Step 4: [(274, [0, 2, 3]), (191, [1, 4])]

    Step 5: [(232, [0, 1]), (215, [2, 3, 4])]

    Step 6: [(158, [0, 4]), (138, [1]), (114, [3])]

    Step 7: [(88, [0]), (69, [4]), (49, [3])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.018}
boxes: [158, 49, 191, 232, 294, 199, 160, 114, 88, 279, 215, 274, 138, 69, 299, 181]
lifters: [96, 138, 48, 134, 74]
step_budget: 8
