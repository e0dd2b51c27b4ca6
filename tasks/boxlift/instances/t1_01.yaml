task: boxlift
id: t1_01
tier: 1
seed: 120252
reference: {answer: 'Step 1: [(93, [0, 1]), (39, [2])]

    Step 2: [(65, [0]), (63, [1]), (26, [2])]

    Step 3: [(25, [0]), (13, [1]), (12, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.002}
boxes: [65, 39, 13, 93, 25, 26, 63, 12]
lifters: [66, 75, 62]
step_budget: 3
