task: pddl_blocksworld
id: t7_04
tier: 7
seed: 720255
reference: {answer: '(move f b g)

    (move c a f)

    (move b h a)

    (move h s3 c)

    (move b a h)

    (move a e s3)

    (move b h a)

    (move e s2 b)

    (move h c e)

    (move c f h)

    (move f g c)

    (move g d f)

    (move d s1 s2)

    (move g f s1)

    (move f c d)

    (move g s1 f)

    (move c h s1)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 6.702}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 - base)\n  (:init\n    (on d s1)\n    (on g d)\n    (clear g)\n    (on e\
  \ s2)\n    (on a e)\n    (on c a)\n    (clear c)\n    (on h s3)\n    (on b h)\n    (on f b)\n    (clear\
  \ f))\n  (:goal (and\n      (on c s1)\n      (on d s2)\n      (on f d)\n      (on g f)\n      (on a\
  \ s3)\n      (on b a)\n      (on e b)\n      (on h e))))\n"
objects: 11
