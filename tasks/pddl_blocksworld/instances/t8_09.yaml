task: pddl_blocksworld
id: t8_09
tier: 8
seed: 820260
reference: {answer: '(move g f h)

    (move f e g)

    (move e a f)

    (move a c s1)

    (move d s3 a)

    (move e f d)

    (move f g c)

    (move g h e)

    (move h b f)

    (move b s4 s3)

    (move g e b)', cost: 11.0, lower_bound: 11.0, bound_method: 'A* with LM-cut (admissible) completed:
    the plan is optimal', proven: true, solver: fast-downward astar(lmcut()), seconds: 1.215}
problem: "(define (problem blocksworld)\n  (:domain blocksworld-stacks)\n  (:objects\n    a b c d e f\
  \ g h - block\n    s1 s2 s3 s4 - base)\n  (:init\n    (clear s1)\n    (on c s2)\n    (on a c)\n    (on\
  \ e a)\n    (on f e)\n    (on g f)\n    (clear g)\n    (on d s3)\n    (clear d)\n    (on b s4)\n   \
  \ (on h b)\n    (clear h))\n  (:goal (and\n      (on a s1)\n      (on d a)\n      (on e d)\n      (on\
  \ c s2)\n      (on f c)\n      (on h f)\n      (on b s3)\n      (on g b)\n      (clear s4))))\n"
objects: 12
