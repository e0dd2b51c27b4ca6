task: boxlift
id: t9_00
tier: 9
seed: 920251
reference: {answer: 'Step 1: [(395, [2, 4, 5]), (382, [0, 1, 3, 6])]

    Step 2: [(370, [0, 1, 2, 5]), (354, [3, 4, 6])]

    Step 3: [(351, [0, 2, 4]), (316, [1, 3, 6]), (80, [5])]

    Step 4: [(298, [2, 4]), (235, [0, 1, 5]), (216, [3, 6])]

    Step 5: [(212, [1, 2]), (211, [0, 4]), (164, [6]), (154, [3, 5])]

    Step 6: [(149, [0, 3]), (148, [4]), (79, [1]), (65, [5]), (49, [2]), (45, [6])]', cost: 6.0, lower_bound: 6.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.03}
boxes: [298, 316, 164, 149, 370, 79, 80, 45, 65, 49, 354, 395, 212, 382, 211, 216, 148, 235, 154, 351]
lifters: [62, 82, 138, 87, 167, 92, 168]
step_budget: 8
