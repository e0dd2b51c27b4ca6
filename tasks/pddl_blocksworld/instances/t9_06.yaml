task: pddl_blocksworld
id: t9_06
tier: 9
seed: 920257
reference: {answer: '(move g s3 f)

    (move d a g)

    (move a c s3)

    (move d g a)

    (move c h d)

    (move h b g)

    (move b s2 c)

    (move h g b)

    (move g f s2)

    (move h b g)

    (move f i h)

    (move i e f)

    (move e s1 i)

    (move b c s1)

    (move c d b)

    (move d a c)

    (move e i d)

    (move i f a)

    (move f h e)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 7.164}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on e s1)\n    (on i e)\n    (on f i)\n    (clear\
  \ f)\n    (on b s2)\n    (on h b)\n    (on c h)\n    (on a c)\n    (on d a)\n    (clear d)\n    (on\
  \ g s3)\n    (clear g))\n  (:goal (and\n      (on b s1)\n      (on c b)\n      (on d c)\n      (on e\
  \ d)\n      (on f e)\n      (on g s2)\n      (on h g)\n      (on a s3)\n      (on i a))))\n"
objects: 12
