task: boxlift
id: t12_04
tier: 12
seed: 1220255
reference: {answer: 'Step 1: [(379, [3, 5]), (374, [1, 2, 6]), (260, [0, 4])]

    Step 2: [(325, [4, 6]), (282, [1, 3]), (280, [0, 5]), (142, [2])]

    Step 3: [(276, [1, 3]), (272, [0, 5]), (258, [2, 6]), (124, [4])]

    Step 4: [(253, [0, 2]), (239, [1, 6]), (233, [3, 4]), (197, [5])]

    Step 5: [(228, [1, 2]), (217, [0, 6]), (211, [3, 4]), (180, [5])]

    Step 6: [(203, [1, 2]), (203, [0, 6]), (201, [3, 4]), (120, [5])]

    Step 7: [(110, [2]), (87, [1]), (68, [0]), (63, [6]), (40, [4])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.061}
boxes: [180, 233, 228, 276, 253, 124, 260, 211, 239, 282, 203, 63, 201, 374, 142, 379, 272, 197, 110,
  120, 68, 217, 40, 325, 87, 258, 203, 280]
lifters: [104, 96, 149, 190, 166, 199, 160]
step_budget: 9
