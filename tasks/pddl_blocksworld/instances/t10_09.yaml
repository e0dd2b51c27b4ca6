task: pddl_blocksworld
id: t10_09
tier: 10
seed: 1020260
reference: {answer: '(move h d g)

    (move d e f)

    (move e c h)

    (move c i s2)

    (move d f c)

    (move f a d)

    (move a s1 i)

    (move e h s1)

    (move h g f)

    (move g s3 e)

    (move a i s3)

    (move i b g)

    (move b s4 a)

    (move h f b)

    (move i g h)', cost: 15.0, lower_bound: 15.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 3.569}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on a s1)\n    (on f a)\n    (clear f)\n   \
  \ (clear s2)\n    (on g s3)\n    (clear g)\n    (on b s4)\n    (on i b)\n    (on c i)\n    (on e c)\n\
  \    (on d e)\n    (on h d)\n    (clear h))\n  (:goal (and\n      (on e s1)\n      (on g e)\n      (on\
  \ c s2)\n      (on d c)\n      (on f d)\n      (on a s3)\n      (on b a)\n      (on h b)\n      (on\
  \ i h)\n      (clear s4))))\n"
objects: 13
