task: boxlift
id: t3_03
tier: 3
seed: 320254
reference: {answer: 'Step 1: [(292, [1, 2, 3, 4]), (148, [0])]

    Step 2: [(282, [1, 2, 3, 4]), (125, [0])]

    Step 3: [(274, [1, 2, 3]), (186, [0, 4])]

    Step 4: [(273, [1, 2, 3]), (99, [0]), (34, [4])]

    Step 5: [(256, [1, 2, 3]), (83, [0]), (30, [4])]

    Step 6: [(247, [1, 2, 3]), (58, [0])]

    Step 7: [(218, [2, 3]), (211, [0, 1, 4])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.016}
boxes: [218, 186, 58, 274, 282, 83, 148, 99, 34, 30, 247, 273, 256, 292, 211, 125]
lifters: [160, 40, 157, 77, 41]
step_budget: 10
