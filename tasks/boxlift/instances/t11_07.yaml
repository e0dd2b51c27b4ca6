task: boxlift
id: t11_07
tier: 11
seed: 1120258
reference: {answer: 'Step 1: [(381, [0, 1, 5]), (235, [2, 3, 4])]

    Step 2: [(380, [1, 3, 5]), (277, [0, 2, 4])]

    Step 3: [(375, [1, 2, 4]), (281, [0, 3, 5])]

    Step 4: [(356, [0, 2, 5]), (287, [1, 3, 4])]

    Step 5: [(345, [2, 3, 5]), (308, [0, 1, 4])]

    Step 6: [(343, [2, 3, 5]), (302, [0, 1, 4])]

    Step 7: [(330, [0, 2, 3, 4]), (317, [1, 5])]

    Step 8: [(286, [3, 4, 5]), (200, [0, 2]), (165, [1])]

    Step 9: [(182, [2, 3]), (163, [1]), (157, [0, 5]), (69, [4])]

    Step 10: [(154, [5]), (110, [0, 3]), (100, [2]), (96, [1]), (68, [4])]

    Step 11: [(95, [0, 3]), (62, [4])]', cost: 11.0, lower_bound: 11.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.132}
boxes: [68, 343, 110, 287, 380, 345, 308, 157, 96, 163, 235, 62, 69, 200, 182, 95, 154, 381, 356, 281,
  286, 302, 100, 330, 277, 317, 165, 375]
lifters: [68, 167, 137, 58, 74, 155]
step_budget: 12
