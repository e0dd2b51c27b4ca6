task: pddl_blocksworld
id: t1_03
tier: 1
seed: 120254
reference: {answer: '(move e c a)

    (move c s3 b)

    (move e a c)

    (move a d e)

    (move d s2 s3)

    (move a e s2)

    (move e c a)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.272}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on d s2)\n    (on a d)\n\
  \    (clear a)\n    (on c s3)\n    (on e c)\n    (clear e))\n  (:goal (and\n      (on b s1)\n      (on\
  \ c b)\n      (on a s2)\n      (on e a)\n      (on d s3))))\n"
objects: 8
