task: boxlift
id: t5_03
tier: 5
seed: 520254
reference: {answer: 'Step 1: [(397, [3, 4, 5]), (385, [0, 1, 2])]

    Step 2: [(385, [3, 4, 5]), (340, [0, 2]), (183, [1])]

    Step 3: [(334, [3, 5]), (320, [0, 2]), (282, [1, 4])]

    Step 4: [(279, [1, 4]), (270, [3, 5]), (247, [0, 2])]

    Step 5: [(224, [4, 5]), (221, [2, 3]), (211, [0, 1])]

    Step 6: [(208, [4, 5]), (160, [3]), (137, [2]), (123, [0]), (116, [1])]

    Step 7: [(112, [5]), (103, [3]), (86, [4]), (77, [2]), (48, [0])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.025}
boxes: [385, 247, 320, 123, 224, 103, 334, 160, 112, 77, 282, 340, 183, 116, 397, 137, 221, 48, 86, 208,
  211, 270, 385, 279]
lifters: [183, 197, 180, 175, 92, 160]
step_budget: 8
