task: boxlift
id: t5_05
tier: 5
seed: 520256
reference: {answer: 'Step 1: [(383, [1, 4, 5]), (240, [0, 2, 3])]

    Step 2: [(379, [1, 4, 5]), (233, [0, 2, 3])]

    Step 3: [(338, [0, 2, 3, 4]), (278, [1, 5])]

    Step 4: [(335, [1, 2, 3]), (300, [0, 4, 5])]

    Step 5: [(327, [1, 2, 3]), (270, [0, 4, 5])]

    Step 6: [(322, [1, 2, 3]), (258, [0, 4, 5])]

    Step 7: [(319, [1, 2, 3]), (219, [4, 5]), (54, [0])]

    Step 8: [(169, [2, 3]), (137, [1]), (127, [0, 4]), (117, [5])]

    Step 9: [(114, [0, 2]), (98, [3]), (82, [4]), (77, [1]), (50, [5])]', cost: 9.0, lower_bound: 9.0,
  bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration
    LP bounds; LP diving; CP-SAT per step count (1 worker)', seconds: 0.026}
boxes: [98, 137, 219, 54, 383, 379, 127, 270, 327, 338, 114, 300, 169, 258, 50, 82, 322, 319, 77, 335,
  240, 117, 278, 233]
lifters: [61, 142, 59, 134, 85, 157]
step_budget: 11
