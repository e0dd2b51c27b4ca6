task: boxlift
id: t12_03
tier: 12
seed: 1220254
reference: {answer: 'Step 1: [(315, [1, 4]), (294, [0, 5]), (252, [2, 6]), (45, [3])]

    Step 2: [(326, [0, 5]), (307, [1, 4]), (200, [2, 6]), (53, [3])]

    Step 3: [(329, [1, 5]), (230, [2, 4]), (205, [0, 3]), (121, [6])]

    Step 4: [(324, [3, 5, 6]), (267, [2, 4]), (231, [0, 1])]

    Step 5: [(307, [1, 6]), (267, [0, 2]), (214, [4, 5])]

    Step 6: [(346, [1, 5]), (217, [2, 4]), (84, [0]), (83, [6]), (48, [3])]

    Step 7: [(259, [0, 4]), (184, [3, 5]), (133, [1]), (98, [2]), (76, [6])]', cost: 7.0, lower_bound: 7.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 3.744}
boxes: [346, 45, 267, 184, 267, 217, 315, 133, 121, 76, 83, 200, 48, 329, 98, 259, 294, 326, 53, 214,
  324, 205, 231, 252, 307, 230, 84, 307]
lifters: [154, 172, 123, 54, 149, 174, 142]
step_budget: 8
