task: pddl_blocksworld
id: t2_05
tier: 2
seed: 220256
reference: {answer: '(move b c d)

    (move c e b)

    (move e a s3)

    (move a s2 s1)

    (move c b a)

    (move b d s2)

    (move c a b)

    (move d s4 a)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.72}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e -\
  \ block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on a s2)\n    (on e a)\n    (on c e)\n\
  \    (on b c)\n    (clear b)\n    (clear s3)\n    (on d s4)\n    (clear d))\n  (:goal (and\n      (on\
  \ a s1)\n      (on d a)\n      (on b s2)\n      (on c b)\n      (on e s3)\n      (clear s4))))\n"
objects: 9
