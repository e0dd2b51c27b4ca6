task: boxlift
id: t4_02
tier: 4
seed: 420253
reference: {answer: 'Step 1: [(363, [1, 4, 5]), (327, [0, 2, 3])]

    Step 2: [(386, [1, 2, 4]), (183, [0, 5]), (97, [3])]

    Step 3: [(298, [0, 2, 3]), (180, [1, 5]), (169, [4])]

    Step 4: [(400, [1, 3, 4]), (188, [0, 2]), (54, [5])]

    Step 5: [(339, [0, 1, 3]), (163, [4]), (113, [2, 5])]

    Step 6: [(341, [0, 1, 5]), (199, [2, 4]), (69, [3])]

    Step 7: [(210, [4, 5]), (204, [1, 2]), (175, [0, 3])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 10.811}
boxes: [54, 113, 339, 180, 69, 210, 400, 199, 188, 163, 386, 363, 341, 327, 175, 97, 183, 298, 204, 169]
lifters: [168, 157, 60, 99, 169, 59]
step_budget: 9
