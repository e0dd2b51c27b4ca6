task: pddl_blocksworld
id: t11_08
tier: 11
seed: 1120259
reference: {answer: '(move d c h)

    (move c j a)

    (move j s3 d)

    (move c a s3)

    (move a e j)

    (move e g c)

    (move g f a)

    (move f b e)

    (move g a f)

    (move a j g)

    (move j d a)

    (move d h b)

    (move h i d)

    (move i s2 h)

    (move j a i)

    (move a g s2)', cost: 16.0, lower_bound: 16.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 2.465}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on b s1)\n    (on f b)\n    (on g f)\n    (on\
  \ e g)\n    (on a e)\n    (clear a)\n    (on i s2)\n    (on h i)\n    (clear h)\n    (on j s3)\n   \
  \ (on c j)\n    (on d c)\n    (clear d))\n  (:goal (and\n      (on b s1)\n      (on d b)\n      (on\
  \ h d)\n      (on i h)\n      (on j i)\n      (on a s2)\n      (on c s3)\n      (on e c)\n      (on\
  \ f e)\n      (on g f))))\n"
objects: 13
