task: boxlift
id: t2_01
tier: 2
seed: 220252
reference: {answer: 'Step 1: [(196, [0, 1]), (165, [2, 3])]

    Step 2: [(143, [0, 1]), (139, [2, 3])]

    Step 3: [(136, [0, 1]), (112, [2]), (36, [3])]

    Step 4: [(78, [0]), (65, [1]), (62, [2]), (29, [3])]

    Step 5: [(59, [0])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat:
    counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)',
  seconds: 0.013}
boxes: [143, 65, 139, 196, 29, 165, 62, 136, 78, 36, 112, 59]
lifters: [118, 120, 117, 57]
step_budget: 5
