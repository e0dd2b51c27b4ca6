task: boxlift
id: t11_09
tier: 11
seed: 1120260
reference: {answer: 'Step 1: [(372, [2, 3, 4]), (235, [0, 1, 5])]

    Step 2: [(369, [2, 3, 4]), (214, [0, 1, 5])]

    Step 3: [(368, [2, 3, 4]), (214, [0, 1, 5])]

    Step 4: [(310, [1, 4, 5]), (288, [0, 2, 3])]

    Step 5: [(274, [0, 1, 3]), (249, [4, 5]), (87, [2])]

    Step 6: [(210, [0, 4]), (209, [2, 3]), (175, [1, 5])]

    Step 7: [(207, [1, 3]), (190, [2, 5]), (188, [0, 4])]

    Step 8: [(183, [1, 4]), (180, [0, 5]), (169, [2, 3])]

    Step 9: [(152, [0, 2]), (141, [4]), (122, [3]), (109, [5]), (53, [1])]

    Step 10: [(105, [5]), (69, [2]), (45, [1])]', cost: 10.0, lower_bound: 10.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.026}
boxes: [214, 235, 369, 188, 109, 45, 87, 175, 183, 249, 53, 310, 214, 122, 288, 169, 105, 180, 372, 69,
  210, 207, 274, 152, 368, 190, 141, 209]
lifters: [66, 61, 90, 147, 145, 116]
step_budget: 12
