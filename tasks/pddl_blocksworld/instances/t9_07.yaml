task: pddl_blocksworld
id: t9_07
tier: 9
seed: 920258
reference: {answer: '(move c d f)

    (move h b d)

    (move b e h)

    (move e a b)

    (move a g e)

    (move g s2 a)

    (move c f s2)

    (move f i c)

    (move i s1 f)

    (move g a i)

    (move a e s1)

    (move e b g)

    (move b h a)

    (move h d e)

    (move d s3 b)

    (move h e s3)

    (move e g d)

    (move g i e)

    (move h s3 g)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.125}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on i s1)\n    (on f i)\n    (clear f)\n    (on\
  \ g s2)\n    (on a g)\n    (on e a)\n    (on b e)\n    (on h b)\n    (clear h)\n    (on d s3)\n    (on\
  \ c d)\n    (clear c))\n  (:goal (and\n      (on a s1)\n      (on b a)\n      (on d b)\n      (on e\
  \ d)\n      (on g e)\n      (on h g)\n      (on c s2)\n      (on f c)\n      (on i f)\n      (clear\
  \ s3))))\n"
objects: 12
