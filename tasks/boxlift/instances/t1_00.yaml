task: boxlift
id: t1_00
tier: 1
seed: 120251
reference: {answer: 'Step 1: [(88, [0, 1]), (49, [2])]

    Step 2: [(85, [0, 1]), (49, [2])]

    Step 3: [(79, [0]), (74, [1]), (35, [2])]

    Step 4: [(33, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat:
    counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)',
  seconds: 0.012}
boxes: [35, 49, 33, 74, 49, 85, 88, 79]
lifters: [80, 74, 53]
step_budget: 4
