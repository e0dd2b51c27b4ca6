task: boxlift
id: t8_05
tier: 8
seed: 820256
reference: {answer: 'Step 1: [(269, [0, 2, 5]), (267, [1, 3, 4])]

    Step 2: [(243, [1, 2, 3]), (235, [0, 4, 5])]

    Step 3: [(224, [1, 2, 5]), (217, [0, 3]), (84, [4])]

    Step 4: [(193, [3, 4]), (192, [0, 1]), (136, [2, 5])]

    Step 5: [(187, [1, 3]), (164, [0, 2]), (135, [4, 5])]

    Step 6: [(109, [0]), (47, [2]), (37, [1])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.07}
boxes: [37, 47, 135, 136, 224, 243, 217, 164, 84, 267, 235, 193, 109, 192, 269, 187]
lifters: [120, 90, 55, 98, 95, 94]
step_budget: 7
