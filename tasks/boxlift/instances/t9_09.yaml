task: boxlift
id: t9_09
tier: 9
seed: 920260
reference: {answer: 'Step 1: [(372, [0, 4, 5]), (372, [1, 2, 3]), (192, [6])]

    Step 2: [(309, [2, 4]), (307, [0, 6]), (303, [1, 3, 5])]

    Step 3: [(268, [0, 3]), (257, [2, 5]), (226, [1, 4]), (167, [6])]

    Step 4: [(205, [0, 5]), (204, [3, 4]), (165, [2]), (159, [6]), (142, [1])]

    Step 5: [(132, [0]), (63, [5]), (60, [3]), (55, [4]), (50, [1])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.044}
boxes: [63, 50, 167, 205, 372, 55, 132, 372, 159, 307, 142, 309, 257, 60, 204, 268, 192, 303, 226, 165]
lifters: [134, 154, 173, 135, 147, 91, 193]
step_budget: 6
