task: boxlift
id: t1_09
tier: 1
seed: 120260
reference: {answer: 'Step 1: [(98, [0, 1]), (80, [2])]

    Step 2: [(94, [0, 1]), (61, [2])]

    Step 3: [(51, [0]), (44, [1]), (44, [2])]

    Step 4: [(21, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat:
    counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)',
  seconds: 0.012}
boxes: [98, 61, 21, 44, 94, 44, 51, 80]
lifters: [65, 51, 80]
step_budget: 4
