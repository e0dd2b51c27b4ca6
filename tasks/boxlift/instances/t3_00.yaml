task: boxlift
id: t3_00
tier: 3
seed: 320251
reference: {answer: 'Step 1: [(289, [0, 2, 4]), (118, [1, 3])]

    Step 2: [(271, [1, 3, 4]), (152, [0, 2])]

    Step 3: [(242, [0, 3, 4]), (144, [1, 2])]

    Step 4: [(239, [0, 3, 4]), (139, [1, 2])]

    Step 5: [(227, [1, 2, 3]), (92, [4]), (50, [0])]

    Step 6: [(62, [3]), (61, [1]), (61, [2]), (44, [0]), (43, [4])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.022}
boxes: [239, 289, 43, 62, 118, 92, 50, 242, 271, 139, 144, 61, 61, 152, 44, 227]
lifters: [53, 72, 99, 63, 137]
step_budget: 8
