task: pddl_blocksworld
id: t2_08
tier: 2
seed: 220259
reference: {answer: '(move a c b)

    (move c d s1)

    (move d s4 c)

    (move a b s4)

    (move e s2 d)

    (move b s3 s2)

    (move a s4 s3)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.639}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on e s2)\n    (clear e)\n    (on b\
  \ s3)\n    (clear b)\n    (on d s4)\n    (on c d)\n    (on a c)\n    (clear a))\n  (:goal (and\n   \
  \   (on c s1)\n      (on d c)\n      (on e d)\n      (on b s2)\n      (on a s3)\n      (clear s4))))\n"
objects: 9
