task: boxlift
id: t2_07
tier: 2
seed: 220258
reference: {answer: 'Step 1: [(150, [0, 2]), (81, [1, 3])]

    Step 2: [(155, [0, 2]), (56, [1]), (20, [3])]

    Step 3: [(120, [0, 3]), (98, [1, 2])]

    Step 4: [(169, [0, 2, 3]), (40, [1])]

    Step 5: [(74, [0]), (70, [2, 3]), (40, [1])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.246}
boxes: [40, 56, 70, 74, 169, 150, 120, 81, 20, 98, 40, 155]
lifters: [105, 60, 50, 30]
step_budget: 6
