task: boxlift
id: t3_02
tier: 3
seed: 320253
reference: {answer: 'Step 1: [(288, [0, 2, 3, 4]), (52, [1])]

    Step 2: [(284, [0, 2, 3, 4]), (33, [1])]

    Step 3: [(281, [0, 2, 3, 4])]

    Step 4: [(280, [0, 2, 3, 4])]

    Step 5: [(247, [0, 1, 2, 4]), (61, [3])]

    Step 6: [(244, [0, 1, 2, 4])]

    Step 7: [(217, [0, 1, 2]), (121, [3, 4])]

    Step 8: [(183, [0, 1, 3]), (136, [2, 4])]

    Step 9: [(118, [0, 3]), (97, [2]), (96, [1, 4])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.018}
boxes: [33, 118, 183, 284, 52, 247, 136, 281, 96, 121, 288, 97, 280, 217, 61, 244]
lifters: [50, 58, 110, 75, 56]
step_budget: 10
