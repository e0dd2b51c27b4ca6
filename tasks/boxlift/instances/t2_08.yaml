task: boxlift
id: t2_08
tier: 2
seed: 220259
reference: {answer: 'Step 1: [(188, [0, 1, 2, 3])]

    Step 2: [(179, [0, 1, 2]), (37, [3])]

    Step 3: [(166, [0, 1, 2]), (30, [3])]

    Step 4: [(164, [0, 1, 2])]

    Step 5: [(140, [0, 1, 2])]

    Step 6: [(132, [0, 1]), (55, [2, 3])]

    Step 7: [(123, [0, 1]), (55, [2, 3])]

    Step 8: [(112, [0, 1])]', cost: 8.0, lower_bound: 8.0, bound_method: cp-sat infeasibility of fewer
    steps, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds;
    LP diving; CP-SAT per step count (1 worker)', seconds: 0.096}
boxes: [164, 55, 30, 37, 132, 140, 166, 123, 188, 112, 55, 179]
lifters: [76, 58, 45, 37]
step_budget: 8
