task: pddl_blocksworld
id: t11_09
tier: 11
seed: 1120260
reference: {answer: '(move g b f)

    (move b a g)

    (move e j a)

    (move j h b)

    (move h s1 j)

    (move e a h)

    (move a c s1)

    (move e h a)

    (move h j e)

    (move j b h)

    (move c s2 j)

    (move b g s2)

    (move c j b)

    (move g f c)

    (move f i j)

    (move i d f)

    (move g c i)

    (move d s3 c)

    (move g i d)

    (move i f g)

    (move f j s3)', cost: 21.0, lower_bound: 21.0, bound_method: 'A* with astar(ipdb()) (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(ipdb()), seconds: 9.249}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h i j - block\n    s1 s2 s3 - base)\n  (:init\n    (on h s1)\n    (on j h)\n    (on e j)\n    (clear\
  \ e)\n    (on c s2)\n    (on a c)\n    (on b a)\n    (on g b)\n    (clear g)\n    (on d s3)\n    (on\
  \ i d)\n    (on f i)\n    (clear f))\n  (:goal (and\n      (on a s1)\n      (on e a)\n      (on h e)\n\
  \      (on j h)\n      (on b s2)\n      (on c b)\n      (on d c)\n      (on g d)\n      (on i g)\n \
  \     (on f s3))))\n"
objects: 13
