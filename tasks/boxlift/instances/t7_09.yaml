task: boxlift
id: t7_09
tier: 7
seed: 720260
reference: {answer: 'Step 1: [(190, [1, 3, 4]), (104, [0, 2])]

    Step 2: [(181, [0, 1, 3]), (91, [2, 4])]

    Step 3: [(170, [0, 1, 3]), (87, [2, 4])]

    Step 4: [(161, [3, 4]), (83, [0, 1]), (40, [2])]

    Step 5: [(158, [2, 3])]

    Step 6: [(150, [0, 3])]

    Step 7: [(150, [0, 3])]', cost: 7.0, lower_bound: 7.0, bound_method: cp-sat infeasibility of fewer
    steps, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds;
    LP diving; CP-SAT per step count (1 worker)', seconds: 0.181}
boxes: [170, 91, 87, 104, 150, 161, 158, 150, 83, 190, 181, 40]
lifters: [53, 31, 54, 104, 58]
step_budget: 9
