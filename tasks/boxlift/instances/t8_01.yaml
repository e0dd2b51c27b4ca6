task: boxlift
id: t8_01
tier: 8
seed: 820252
reference: {answer: 'Step 1: [(299, [0, 1, 2]), (264, [3, 4, 5])]

    Step 2: [(288, [0, 4, 5]), (138, [1, 3]), (107, [2])]

    Step 3: [(229, [2, 5]), (206, [1, 3, 4]), (90, [0])]

    Step 4: [(296, [0, 3, 5]), (108, [2]), (44, [1]), (39, [4])]

    Step 5: [(153, [2, 4]), (133, [0, 1]), (124, [5]), (70, [3])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 1.199}
boxes: [107, 133, 153, 296, 229, 90, 70, 39, 264, 299, 108, 206, 138, 44, 124, 288]
lifters: [103, 87, 112, 76, 65, 125]
step_budget: 6
