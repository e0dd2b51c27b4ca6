task: boxlift
id: t7_04
tier: 7
seed: 720255
reference: {answer: 'Step 1: [(166, [0, 2]), (165, [1, 3]), (45, [4])]

    Step 2: [(159, [0, 1]), (114, [2, 4]), (109, [3])]

    Step 3: [(113, [0, 4]), (97, [3]), (93, [2]), (67, [1])]

    Step 4: [(42, [4]), (37, [0])]', cost: 4.0, lower_bound: 4.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.017}
boxes: [109, 114, 45, 97, 67, 166, 113, 159, 37, 93, 165, 42]
lifters: [79, 84, 94, 111, 47]
step_budget: 5
