task: boxlift
id: t6_05
tier: 6
seed: 620256
reference: {answer: 'Step 1: [(97, [0, 3]), (89, [1, 2])]

    Step 2: [(61, [3]), (60, [2]), (56, [0, 1])]

    Step 3: [(51, [3]), (29, [0]), (20, [1])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.016}
boxes: [61, 29, 97, 89, 56, 60, 20, 51]
lifters: [41, 42, 69, 63]
step_budget: 4
