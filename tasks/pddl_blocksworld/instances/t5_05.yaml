task: pddl_blocksworld
id: t5_05
tier: 5
seed: 520256
reference: {answer: '(move c s1 a)

    (move b g s1)

    (move c a b)

    (move a d g)

    (move d s2 c)

    (move a g s2)

    (move g e a)

    (move e f g)

    (move d c e)

    (move f s3 c)

    (move d e s3)

    (move e g d)

    (move g a e)', cost: 13.0, lower_bound: 13.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.005}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g - block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (clear c)\n    (on d s2)\n    (on a\
  \ d)\n    (clear a)\n    (on f s3)\n    (on e f)\n    (on g e)\n    (on b g)\n    (clear b))\n  (:goal\
  \ (and\n      (on b s1)\n      (on c b)\n      (on f c)\n      (on a s2)\n      (on d s3)\n      (on\
  \ e d)\n      (on g e))))\n"
objects: 10
