task: pddl_blocksworld
id: t4_08
tier: 4
seed: 420259
reference: {answer: '(move f s1 d)

    (move b c s1)

    (move c s3 b)

    (move a e s3)

    (move f d c)

    (move d s2 a)

    (move f c d)

    (move e s4 s2)', cost: 8.0, lower_bound: 8.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.512}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on f s1)\n    (clear f)\n    (on d s2)\n    (clear\
  \ d)\n    (on c s3)\n    (on b c)\n    (clear b)\n    (on e s4)\n    (on a e)\n    (clear a))\n  (:goal\
  \ (and\n      (on b s1)\n      (on c b)\n      (on e s2)\n      (on a s3)\n      (on d a)\n      (on\
  \ f d)\n      (clear s4))))\n"
objects: 10
