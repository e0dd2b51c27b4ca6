task: boxlift
id: t5_01
tier: 5
seed: 520252
reference: {answer: 'Step 1: [(394, [0, 1, 2, 5]), (143, [3, 4])]

    Step 2: [(391, [0, 1, 3, 4]), (105, [5]), (43, [2])]

    Step 3: [(352, [1, 2, 3, 4]), (229, [0, 5])]

    Step 4: [(346, [0, 1, 5]), (228, [2, 3, 4])]

    Step 5: [(342, [0, 1, 5]), (227, [2, 3, 4])]

    Step 6: [(268, [0, 1, 4]), (264, [2, 3, 5])]

    Step 7: [(259, [0, 1, 2]), (245, [3, 5])]

    Step 8: [(220, [0, 5]), (202, [1, 3]), (104, [2, 4])]

    Step 9: [(104, [1]), (100, [3]), (92, [0]), (88, [2, 4]), (88, [5])]

    Step 10: [(73, [0])]', cost: 10.0, lower_bound: 10.0, bound_method: lifter_time_lp, proven: true,
  solver: 'boxlift_cpsat: counting, lifter-time LP and configuration LP bounds; LP diving; CP-SAT per
    step count (1 worker)', seconds: 0.02}
boxes: [264, 143, 104, 43, 391, 88, 104, 394, 346, 229, 105, 228, 259, 227, 268, 220, 352, 245, 342, 202,
  88, 92, 100, 73]
lifters: [92, 119, 56, 119, 63, 137]
step_budget: 11
