task: boxlift
id: t6_02
tier: 6
seed: 620253
reference: {answer: 'Step 1: [(93, [0, 1]), (84, [2, 3])]

    Step 2: [(66, [0, 1]), (61, [2]), (29, [3])]

    Step 3: [(51, [0]), (23, [1]), (19, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.011}
boxes: [84, 51, 29, 19, 23, 93, 61, 66]
lifters: [63, 70, 79, 47]
step_budget: 3
