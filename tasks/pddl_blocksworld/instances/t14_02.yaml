task: pddl_blocksworld
id: t14_02
tier: 14
seed: 1420253
reference: {answer: '(move k j i)

    (move j s2 k)

    (move c b s2)

    (move g a c)

    (move a h b)

    (move h e g)

    (move e s1 h)

    (move a b s1)

    (move b s3 a)

    (move e h b)

    (move j k s3)

    (move k i j)

    (move i f k)

    (move f d e)

    (move h g i)

    (move g c f)

    (move d s4 c)

    (move h i d)

    (move i k h)

    (move k j i)', cost: 20.0, lower_bound: 20.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 38.654}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j k - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (on e s1)\n    (on h e)\n    (on a h)\n\
  \    (on g a)\n    (clear g)\n    (on j s2)\n    (on k j)\n    (clear k)\n    (on b s3)\n    (on c b)\n\
  \    (clear c)\n    (on d s4)\n    (on f d)\n    (on i f)\n    (clear i))\n  (:goal (and\n      (on\
  \ a s1)\n      (on b a)\n      (on e b)\n      (on f e)\n      (on g f)\n      (on c s2)\n      (on\
  \ d c)\n      (on h d)\n      (on i h)\n      (on k i)\n      (on j s3)\n      (clear s4))))\n"
objects: 15
