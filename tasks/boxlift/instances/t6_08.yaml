task: boxlift
id: t6_08
tier: 6
seed: 620259
reference: {answer: 'Step 1: [(84, [0, 1]), (81, [2, 3])]

    Step 2: [(79, [0]), (72, [1, 2]), (72, [3])]

    Step 3: [(39, [0]), (37, [1]), (19, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.011}
boxes: [79, 19, 81, 39, 72, 84, 37, 72]
lifters: [79, 53, 76, 72]
step_budget: 3
