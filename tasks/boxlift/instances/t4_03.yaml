task: boxlift
id: t4_03
tier: 4
seed: 420254
reference: {answer: 'Step 1: [(395, [0, 1, 2]), (394, [3, 4, 5])]

    Step 2: [(360, [0, 1, 2]), (338, [3, 4]), (166, [5])]

    Step 3: [(307, [0, 1, 2]), (294, [3, 4]), (132, [5])]

    Step 4: [(279, [0, 1]), (258, [2, 3]), (224, [4, 5])]

    Step 5: [(181, [0, 1]), (124, [2]), (101, [3]), (93, [4]), (93, [5])]

    Step 6: [(85, [0]), (80, [1]), (51, [2]), (50, [3])]', cost: 6.0, lower_bound: 6.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.012}
boxes: [360, 307, 93, 258, 50, 224, 394, 181, 279, 166, 93, 85, 395, 124, 80, 51, 338, 294, 101, 132]
lifters: [132, 157, 184, 198, 182, 167]
step_budget: 6
