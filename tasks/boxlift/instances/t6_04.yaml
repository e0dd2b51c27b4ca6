task: boxlift
id: t6_04
tier: 6
seed: 620255
reference: {answer: 'Step 1: [(94, [0, 1]), (91, [2, 3])]

    Step 2: [(75, [0]), (71, [1, 2]), (50, [3])]

    Step 3: [(66, [0]), (63, [1, 2]), (27, [3])]', cost: 3.0, lower_bound: 3.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.003}
boxes: [50, 71, 91, 66, 94, 63, 27, 75]
lifters: [78, 62, 55, 57]
step_budget: 3
