task: boxlift
id: t9_04
tier: 9
seed: 920255
reference: {answer: 'Step 1: [(392, [0, 3, 5]), (349, [1, 4, 6]), (55, [2])]

    Step 2: [(341, [0, 2, 3]), (260, [1, 6]), (200, [4, 5])]

    Step 3: [(245, [1, 2]), (237, [3, 6]), (217, [0, 4, 5])]

    Step 4: [(214, [2, 3]), (210, [1, 6]), (208, [0, 5]), (50, [4])]

    Step 5: [(204, [0, 5]), (187, [4, 6]), (175, [3]), (145, [1])]

    Step 6: [(139, [2, 6]), (131, [3]), (119, [1])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.041}
boxes: [145, 214, 349, 217, 139, 175, 50, 210, 245, 208, 200, 237, 260, 55, 131, 392, 204, 119, 187, 341]
lifters: [102, 192, 56, 186, 96, 106, 91]
step_budget: 7
