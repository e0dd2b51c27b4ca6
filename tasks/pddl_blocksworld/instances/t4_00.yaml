task: pddl_blocksworld
id: t4_00
tier: 4
seed: 420251
reference: {answer: '(move c e s4)

    (move e d a)

    (move d s3 b)

    (move e a d)

    (move a f s3)

    (move f s2 e)

    (move c s4 s2)', cost: 7.0, lower_bound: 7.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.594}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on f s2)\n    (on a\
  \ f)\n    (clear a)\n    (on d s3)\n    (on e d)\n    (on c e)\n    (clear c)\n    (clear s4))\n  (:goal\
  \ (and\n      (on b s1)\n      (on d b)\n      (on e d)\n      (on f e)\n      (on c s2)\n      (on\
  \ a s3)\n      (clear s4))))\n"
objects: 10
