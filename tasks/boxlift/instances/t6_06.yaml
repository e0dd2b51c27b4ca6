task: boxlift
id: t6_06
tier: 6
seed: 620257
reference: {answer: 'Step 1: [(97, [0, 1]), (96, [2, 3])]

    Step 2: [(81, [0, 1]), (42, [2]), (27, [3])]

    Step 3: [(27, [0]), (20, [1]), (16, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.003}
boxes: [96, 27, 81, 16, 42, 27, 97, 20]
lifters: [42, 55, 46, 62]
step_budget: 3
