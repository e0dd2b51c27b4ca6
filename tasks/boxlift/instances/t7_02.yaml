task: boxlift
id: t7_02
tier: 7
seed: 720253
reference: {answer: 'Step 1: [(193, [2, 3, 4]), (71, [0, 1])]

    Step 2: [(191, [2, 3, 4]), (70, [0, 1])]

    Step 3: [(142, [1, 2, 3]), (116, [0, 4])]

    Step 4: [(142, [1, 2, 3]), (112, [0, 4])]

    Step 5: [(111, [0, 1, 3]), (56, [4]), (50, [2])]

    Step 6: [(32, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp, proven: true, solver: 'boxlift_cpsat:
    counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per step count (1 worker)',
  seconds: 0.006}
boxes: [142, 56, 32, 112, 142, 191, 111, 50, 71, 70, 116, 193]
lifters: [41, 51, 55, 40, 98]
step_budget: 7
