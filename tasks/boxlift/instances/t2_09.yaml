task: boxlift
id: t2_09
tier: 2
seed: 220260
reference: {answer: 'Step 1: [(173, [0, 1]), (104, [2, 3])]

    Step 2: [(147, [0, 1]), (89, [2, 3])]

    Step 3: [(130, [0, 1]), (73, [2, 3])]

    Step 4: [(121, [0, 1]), (71, [2, 3])]

    Step 5: [(63, [0]), (55, [1]), (28, [2]), (28, [3])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.021}
boxes: [130, 71, 121, 55, 28, 147, 28, 104, 173, 73, 89, 63]
lifters: [90, 99, 68, 41]
step_budget: 5
