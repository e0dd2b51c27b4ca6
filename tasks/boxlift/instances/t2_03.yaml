task: boxlift
id: t2_03
tier: 2
seed: 220254
reference: {answer: 'Step 1: [(198, [0, 2, 3]), (73, [1])]

    Step 2: [(191, [1, 2, 3]), (88, [0])]

    Step 3: [(173, [1, 2, 3]), (84, [0])]

    Step 4: [(153, [0, 2]), (115, [1, 3])]

    Step 5: [(133, [0, 3]), (115, [1, 2])]

    Step 6: [(92, [2, 3]), (84, [0])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.003}
boxes: [115, 133, 115, 88, 84, 92, 191, 173, 198, 73, 84, 153]
lifters: [88, 81, 68, 45]
step_budget: 8
