task: boxlift
id: t4_05
tier: 4
seed: 420256
reference: {answer: 'Step 1: [(373, [1, 2, 5]), (316, [3, 4]), (66, [0])]

    Step 2: [(399, [0, 1, 2, 3]), (197, [5]), (153, [4])]

    Step 3: [(346, [3, 5]), (261, [1, 4]), (66, [0]), (55, [2])]

    Step 4: [(335, [0, 1, 3]), (205, [2, 4]), (185, [5])]

    Step 5: [(368, [0, 3, 4]), (240, [2, 5]), (74, [1])]

    Step 6: [(347, [3, 5]), (208, [2, 4]), (74, [1]), (42, [0])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 3.458}
boxes: [74, 153, 316, 347, 42, 399, 66, 205, 335, 55, 346, 208, 261, 185, 240, 66, 197, 74, 373, 368]
lifters: [70, 113, 63, 164, 159, 198]
step_budget: 8
