task: boxlift
id: t8_02
tier: 8
seed: 820253
reference: {answer: 'Step 1: [(282, [0, 1, 2]), (271, [3, 4, 5])]

    Step 2: [(266, [0, 1, 2]), (228, [3, 4]), (60, [5])]

    Step 3: [(197, [0, 1]), (192, [2, 3]), (159, [4, 5])]

    Step 4: [(156, [0, 1]), (138, [2, 3]), (124, [4]), (55, [5])]

    Step 5: [(118, [0]), (109, [1]), (76, [2]), (63, [3])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.042}
boxes: [192, 124, 60, 109, 156, 159, 55, 138, 271, 266, 197, 282, 76, 118, 63, 228]
lifters: [122, 111, 88, 110, 140, 62]
step_budget: 5
