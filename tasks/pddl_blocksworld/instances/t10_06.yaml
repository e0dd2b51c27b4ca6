task: pddl_blocksworld
id: t10_06
tier: 10
seed: 1020257
reference: {answer: '(move i s1 e)

    (move f g s1)

    (move g h f)

    (move h b g)

    (move b s3 h)

    (move a d s3)

    (move b h a)

    (move d c h)

    (move c s4 b)

    (move d h c)

    (move h g d)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.736}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on i s1)\n    (clear i)\n    (on e s2)\n  \
  \  (clear e)\n    (on b s3)\n    (on h b)\n    (on g h)\n    (on f g)\n    (clear f)\n    (on c s4)\n\
  \    (on d c)\n    (on a d)\n    (clear a))\n  (:goal (and\n      (on f s1)\n      (on g f)\n      (on\
  \ e s2)\n      (on i e)\n      (on a s3)\n      (on b a)\n      (on c b)\n      (on d c)\n      (on\
  \ h d)\n      (clear s4))))\n"
objects: 13
