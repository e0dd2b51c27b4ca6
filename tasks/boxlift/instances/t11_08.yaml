task: boxlift
id: t11_08
tier: 11
seed: 1120259
reference: {answer: 'Step 1: [(394, [0, 2, 3, 5]), (229, [1, 4])]

    Step 2: [(392, [0, 2, 3, 5]), (221, [1, 4])]

    Step 3: [(379, [0, 3, 4, 5]), (284, [1, 2])]

    Step 4: [(356, [1, 2, 4]), (317, [0, 3, 5])]

    Step 5: [(351, [1, 5]), (313, [0, 2, 3, 4])]

    Step 6: [(340, [2, 3, 5]), (213, [0, 1]), (69, [4])]

    Step 7: [(209, [0, 5]), (206, [2, 3, 4]), (166, [1])]

    Step 8: [(161, [2, 4]), (153, [5]), (150, [0, 3]), (148, [1])]

    Step 9: [(118, [0, 4]), (103, [5]), (90, [2]), (78, [3]), (65, [1])]

    Step 10: [(59, [0]), (47, [4]), (44, [2])]', cost: 10.0, lower_bound: 10.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.107}
boxes: [148, 284, 59, 69, 340, 221, 90, 379, 213, 392, 153, 161, 44, 351, 166, 206, 103, 209, 313, 229,
  150, 356, 65, 394, 317, 78, 118, 47]
lifters: [63, 199, 91, 100, 70, 154]
step_budget: 11
