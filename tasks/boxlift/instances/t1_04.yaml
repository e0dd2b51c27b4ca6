task: boxlift
id: t1_04
tier: 1
seed: 120255
reference: {answer: 'Step 1: [(98, [0, 1]), (70, [2])]

    Step 2: [(62, [0]), (61, [1]), (57, [2])]

    Step 3: [(43, [0]), (35, [1]), (26, [2])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.02}
boxes: [57, 98, 26, 62, 61, 35, 43, 70]
lifters: [70, 77, 75]
step_budget: 3
