task: boxlift
id: t10_06
tier: 10
seed: 1020257
reference: {answer: 'Step 1: [(364, [1, 2, 5]), (278, [0, 4]), (258, [3, 6])]

    Step 2: [(372, [0, 3, 5]), (355, [1, 6]), (172, [2, 4])]

    Step 3: [(390, [1, 2, 5]), (356, [3, 4, 6]), (144, [0])]

    Step 4: [(348, [5, 6]), (256, [1, 4]), (241, [0, 3]), (45, [2])]

    Step 5: [(386, [0, 1, 3]), (306, [4, 6]), (142, [5]), (55, [2])]

    Step 6: [(344, [0, 5]), (339, [1, 6]), (200, [2, 3, 4])]

    Step 7: [(290, [1, 4]), (209, [0, 3]), (206, [2, 5]), (175, [6])]', cost: 7.0, lower_bound: 7.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 8.729}
boxes: [45, 200, 339, 348, 241, 278, 386, 144, 175, 55, 258, 306, 209, 355, 372, 256, 172, 142, 344, 364,
  356, 206, 290, 390]
lifters: [178, 171, 56, 75, 121, 166, 198]
step_budget: 9
