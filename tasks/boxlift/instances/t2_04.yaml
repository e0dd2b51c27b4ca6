task: boxlift
id: t2_04
tier: 2
seed: 220255
reference: {answer: 'Step 1: [(191, [1, 3]), (96, [0, 2])]

    Step 2: [(145, [0, 1]), (137, [2, 3])]

    Step 3: [(130, [0, 1]), (130, [2, 3])]

    Step 4: [(126, [0, 1]), (77, [3]), (24, [2])]

    Step 5: [(76, [1]), (68, [3]), (23, [0])]', cost: 5.0, lower_bound: 5.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.002}
boxes: [23, 130, 96, 126, 145, 77, 191, 130, 68, 137, 24, 76]
lifters: [49, 100, 66, 113]
step_budget: 6
