task: pddl_blocksworld
id: t9_00
tier: 9
seed: 920251
reference: {answer: '(move i d c)

    (move d a i)

    (move a s2 d)

    (move b f s2)

    (move f e b)

    (move a d e)

    (move d i f)

    (move i c d)

    (move c s1 i)

    (move a e s1)

    (move c i a)

    (move e h c)

    (move i d e)

    (move h g i)

    (move g s3 h)

    (move d f s3)

    (move f b d)

    (move g h f)

    (move h i g)', cost: 19.0, lower_bound: 19.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 8.3}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i - block\n    s1 s2 s3 - base)\n  (:init\n    (on c s1)\n    (clear c)\n    (on a s2)\n    (on\
  \ d a)\n    (on i d)\n    (clear i)\n    (on g s3)\n    (on h g)\n    (on e h)\n    (on f e)\n    (on\
  \ b f)\n    (clear b))\n  (:goal (and\n      (on a s1)\n      (on c a)\n      (on e c)\n      (on i\
  \ e)\n      (on b s2)\n      (on d s3)\n      (on f d)\n      (on g f)\n      (on h g))))\n"
objects: 12
