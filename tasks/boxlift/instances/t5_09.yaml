task: boxlift
id: t5_09
tier: 5
seed: 520260
reference: {answer: 'Step 1: [(386, [0, 2, 4]), (343, [1, 3, 5])]

    Step 2: [(384, [0, 2, 5]), (336, [1, 3, 4])]

    Step 3: [(374, [0, 1, 2]), (353, [3, 4, 5])]

    Step 4: [(362, [0, 1, 2]), (326, [3, 4, 5])]

    Step 5: [(323, [0, 3]), (321, [1, 2, 4]), (69, [5])]

    Step 6: [(320, [0, 1, 4]), (260, [3, 5]), (148, [2])]

    Step 7: [(200, [0, 1]), (194, [2, 5]), (186, [3, 4])]

    Step 8: [(175, [3]), (158, [1, 5]), (143, [0]), (130, [2])]

    Step 9: [(130, [0]), (111, [2]), (107, [1, 5])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.03}
boxes: [69, 374, 326, 194, 175, 186, 323, 107, 200, 320, 111, 343, 321, 143, 336, 130, 384, 362, 158,
  353, 148, 260, 386, 130]
lifters: [147, 81, 152, 178, 92, 86]
step_budget: 10
