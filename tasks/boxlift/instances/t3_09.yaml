task: boxlift
id: t3_09
tier: 3
seed: 320260
reference: {answer: 'Step 1: [(251, [0, 1, 2, 3, 4])]

    Step 2: [(242, [1, 2, 3, 4]), (41, [0])]

    Step 3: [(242, [1, 2, 3, 4])]

    Step 4: [(210, [0, 1, 2, 4]), (68, [3])]

    Step 5: [(201, [2, 3, 4]), (61, [0, 1])]

    Step 6: [(186, [1, 3, 4]), (55, [0, 2])]

    Step 7: [(171, [0, 2, 3]), (51, [4])]

    Step 8: [(165, [0, 1, 3]), (119, [2, 4])]

    Step 9: [(143, [3, 4])]

    Step 10: [(137, [3, 4])]', cost: 10.0, lower_bound: 10.0, bound_method: cp-sat infeasibility of fewer
    steps, proven: true, solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds;
    LP diving; CP-SAT per step count (1 worker)', seconds: 0.346}
boxes: [242, 210, 68, 61, 55, 171, 201, 119, 186, 137, 143, 165, 242, 51, 41, 251]
lifters: [46, 41, 48, 78, 76]
step_budget: 11
