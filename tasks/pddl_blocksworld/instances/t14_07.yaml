task: pddl_blocksworld
id: t14_07
tier: 14
seed: 1420258
reference: {answer: '(move j h e)

    (move h b j)

    (move b s1 h)

    (move a f s1)

    (move b h a)

    (move k c f)

    (move c g k)

    (move g d b)

    (move h j d)

    (move j e h)

    (move e i j)

    (move i s2 g)

    (move c k s2)

    (move e j c)

    (move k f i)

    (move f s4 e)

    (move k i f)', cost: 17.0, lower_bound: 17.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 6.089}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on b s1)\n    (on h b)\n    (on j h)\n\
  \    (clear j)\n    (on i s2)\n    (on e i)\n    (clear e)\n    (on d s3)\n    (on g d)\n    (on c g)\n\
  \    (on k c)\n    (clear k)\n    (on f s4)\n    (on a f)\n    (clear a))\n  (:goal (and\n      (on\
  \ a s1)\n      (on b a)\n      (on g b)\n      (on i g)\n      (on c s2)\n      (on e c)\n      (on\
  \ f e)\n      (on k f)\n      (on d s3)\n      (on h d)\n      (on j h)\n      (clear s4))))\n"
objects: 15
