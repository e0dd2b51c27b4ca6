task: boxlift
id: t5_04
tier: 5
seed: 520255
reference: {answer: 'Step 1: [(377, [0, 1, 5]), (248, [2, 3, 4])]

    Step 2: [(370, [1, 2, 5]), (242, [0, 3, 4])]

    Step 3: [(344, [0, 1, 3]), (292, [2, 4, 5])]

    Step 4: [(341, [0, 1, 3]), (290, [2, 4, 5])]

    Step 5: [(335, [0, 1, 3]), (272, [2, 4, 5])]

    Step 6: [(236, [0, 1]), (235, [3, 5]), (115, [2, 4])]

    Step 7: [(223, [1, 2]), (220, [0, 5]), (171, [3, 4])]

    Step 8: [(179, [2, 3]), (155, [0, 4]), (109, [1]), (105, [5])]

    Step 9: [(94, [0]), (78, [2]), (73, [3]), (64, [4])]', cost: 9.0, lower_bound: 9.0, bound_method: lifter_time_lp,
  proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving;
    CP-SAT per step count (1 worker)', seconds: 0.031}
boxes: [292, 344, 290, 377, 179, 73, 171, 220, 78, 235, 272, 64, 236, 115, 335, 105, 242, 223, 248, 155,
  370, 341, 109, 94]
lifters: [97, 145, 80, 106, 68, 147]
step_budget: 10
