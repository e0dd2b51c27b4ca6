task: boxlift
id: t8_06
tier: 8
seed: 820257
reference: {answer: 'Step 1: [(269, [2, 4]), (159, [0, 3]), (155, [1]), (81, [5])]

    Step 2: [(291, [1, 4]), (184, [2, 3]), (182, [0, 5])]

    Step 3: [(180, [1, 3]), (144, [2]), (132, [4]), (98, [0]), (67, [5])]

    Step 4: [(198, [2, 3]), (186, [0, 4]), (146, [1]), (64, [5])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.289}
boxes: [144, 155, 98, 159, 64, 146, 184, 198, 132, 67, 182, 81, 291, 180, 186, 269]
lifters: [106, 156, 144, 54, 143, 90]
step_budget: 6
