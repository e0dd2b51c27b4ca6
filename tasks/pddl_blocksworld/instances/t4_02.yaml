task: pddl_blocksworld
id: t4_02
tier: 4
seed: 420253
reference: {answer: '(move f s2 s4)

    (move a c f)

    (move b s1 s2)

    (move c e b)

    (move e d s1)

    (move d s3 c)

    (move a f s3)

    (move e s1 a)

    (move f s4 e)', cost: 9.0, lower_bound: 9.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 0.49}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (clear b)\n    (on f s2)\n    (clear\
  \ f)\n    (on d s3)\n    (on e d)\n    (on c e)\n    (on a c)\n    (clear a)\n    (clear s4))\n  (:goal\
  \ (and\n      (clear s1)\n      (on b s2)\n      (on c b)\n      (on d c)\n      (on a s3)\n      (on\
  \ e a)\n      (on f e)\n      (clear s4))))\n"
objects: 10
