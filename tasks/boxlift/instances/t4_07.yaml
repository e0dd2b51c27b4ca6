task: boxlift
id: t4_07
tier: 4
seed: 420258
reference: {answer: 'Step 1: [(386, [1, 3, 5]), (343, [0, 2, 4])]

    Step 2: [(385, [3, 4, 5]), (377, [0, 1, 2])]

    Step 3: [(367, [0, 1, 2]), (330, [3, 4, 5])]

    Step 4: [(287, [3, 5]), (275, [1, 2, 4]), (120, [0])]

    Step 5: [(262, [3, 5]), (236, [1, 2]), (221, [0, 4])]

    Step 6: [(194, [3]), (185, [4, 5]), (177, [1, 2]), (119, [0])]

    Step 7: [(111, [1]), (73, [5]), (60, [4]), (50, [2])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.05}
boxes: [73, 60, 185, 377, 386, 367, 330, 194, 111, 287, 275, 221, 119, 50, 262, 177, 120, 343, 385, 236]
lifters: [132, 119, 129, 199, 96, 90]
step_budget: 8
