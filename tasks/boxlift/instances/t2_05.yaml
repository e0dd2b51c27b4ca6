task: boxlift
id: t2_05
tier: 2
seed: 220256
reference: {answer: 'Step 1: [(190, [0, 1, 2]), (83, [3])]

    Step 2: [(170, [1, 3]), (133, [0, 2])]

    Step 3: [(158, [2, 3]), (121, [0, 1])]

    Step 4: [(120, [0, 2]), (81, [3]), (56, [1])]

    Step 5: [(78, [0]), (77, [1, 2]), (55, [3])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.003}
boxes: [81, 133, 158, 190, 120, 55, 78, 56, 170, 121, 83, 77]
lifters: [87, 64, 51, 118]
step_budget: 6
