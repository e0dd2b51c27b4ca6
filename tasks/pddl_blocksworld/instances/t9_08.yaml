task: pddl_blocksworld
id: t9_08
tier: 9
seed: 920259
reference: {answer: '(move d i e)

    (move a f i)

    (move f s1 a)

    (move d e s1)

    (move e b d)

    (move f a e)

    (move a i b)

    (move i c f)

    (move c s2 i)

    (move a b s2)

    (move c i a)

    (move b h i)

    (move h g c)

    (move g s3 h)

    (move b i s3)

    (move i f b)

    (move g h f)

    (move i b g)', cost: 18.0, lower_bound: 18.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 5.427}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on f s1)\n    (on a f)\n    (clear a)\n    (on\
  \ c s2)\n    (on i c)\n    (on d i)\n    (clear d)\n    (on g s3)\n    (on h g)\n    (on b h)\n    (on\
  \ e b)\n    (clear e))\n  (:goal (and\n      (on d s1)\n      (on e d)\n      (on f e)\n      (on g\
  \ f)\n      (on i g)\n      (on a s2)\n      (on c a)\n      (on h c)\n      (on b s3))))\n"
objects: 12
