task: boxlift
id: t2_06
tier: 2
seed: 220257
reference: {answer: 'Step 1: [(175, [1, 2]), (141, [0, 3])]

    Step 2: [(173, [1, 2]), (109, [0, 3])]

    Step 3: [(149, [1, 3]), (102, [2]), (52, [0])]

    Step 4: [(94, [2]), (87, [3]), (83, [0, 1])]

    Step 5: [(35, [0]), (27, [1])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.003}
boxes: [175, 141, 149, 87, 52, 173, 94, 27, 109, 35, 83, 102]
lifters: [61, 70, 111, 87]
step_budget: 6
