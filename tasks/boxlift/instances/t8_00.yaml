task: boxlift
id: t8_00
tier: 8
seed: 820251
reference: {answer: 'Step 1: [(293, [0, 1, 2, 5]), (156, [3, 4])]

    Step 2: [(273, [1, 2, 3, 4]), (176, [0, 5])]

    Step 3: [(258, [0, 1, 4]), (202, [2, 3, 5])]

    Step 4: [(245, [0, 1, 5]), (194, [2, 3, 4])]

    Step 5: [(238, [1, 2, 4, 5]), (222, [0, 3])]

    Step 6: [(187, [1, 4, 5]), (149, [0, 2]), (92, [3])]

    Step 7: [(148, [1, 3]), (145, [0, 2]), (127, [4, 5])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.034}
boxes: [238, 273, 194, 187, 245, 176, 127, 258, 202, 145, 222, 149, 92, 148, 293, 156]
lifters: [124, 60, 48, 98, 75, 61]
step_budget: 10
