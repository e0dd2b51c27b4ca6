task: boxlift
id: t2_00
tier: 2
seed: 220251
reference: {answer: 'Step 1: [(189, [0, 1, 2]), (62, [3])]

    Step 2: [(189, [0, 1, 2]), (55, [3])]

    Step 3: [(181, [0, 1, 2]), (54, [3])]

    Step 4: [(169, [0, 1, 2]), (41, [3])]

    Step 5: [(139, [0, 1]), (87, [2, 3])]

    Step 6: [(133, [0, 1]), (21, [2])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.016}
boxes: [87, 62, 55, 169, 189, 21, 54, 139, 41, 189, 133, 181]
lifters: [87, 76, 46, 74]
step_budget: 6
