task: boxlift
id: t7_05
tier: 7
seed: 720256
reference: {answer: 'Step 1: [(186, [1, 2, 3]), (123, [0, 4])]

    Step 2: [(180, [0, 2, 4]), (111, [1, 3])]

    Step 3: [(139, [2, 3]), (75, [0, 1]), (52, [4])]

    Step 4: [(71, [3]), (43, [1]), (32, [2]), (28, [0]), (23, [4])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.012}
boxes: [180, 123, 71, 52, 139, 23, 75, 186, 28, 43, 111, 32]
lifters: [59, 46, 58, 84, 64]
step_budget: 5
