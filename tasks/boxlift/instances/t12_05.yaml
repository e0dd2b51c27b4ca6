task: boxlift
id: t12_05
tier: 12
seed: 1220256
reference: {answer: 'Step 1: [(392, [2, 3, 5]), (382, [0, 1, 4, 6])]

    Step 2: [(346, [2, 5]), (341, [0, 1, 3]), (111, [4, 6])]

    Step 3: [(328, [2, 5]), (284, [0, 1]), (193, [3, 4, 6])]

    Step 4: [(283, [1, 5]), (276, [2, 3, 6]), (256, [0, 4])]

    Step 5: [(264, [1, 5]), (262, [2, 3, 6]), (251, [0, 4])]

    Step 6: [(226, [2, 4]), (225, [1, 3, 6]), (217, [0, 5])]

    Step 7: [(202, [2, 3]), (161, [1, 6]), (150, [5]), (144, [0]), (59, [4])]

    Step 8: [(108, [3, 6]), (96, [2]), (93, [1]), (84, [5]), (58, [4]), (52, [0])]', cost: 8.0, lower_bound: 8.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.1}
boxes: [392, 217, 161, 108, 59, 276, 96, 262, 283, 284, 256, 382, 264, 328, 346, 93, 202, 144, 193, 226,
  52, 225, 84, 111, 341, 251, 58, 150]
lifters: [190, 95, 157, 63, 70, 189, 67]
step_budget: 9
