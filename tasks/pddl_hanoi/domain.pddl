; Towers of Hanoi (typed): move one clear disc at a time onto a peg or a larger disc.
(define (domain hanoi)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place - object disc peg - place)
  (:predicates (on ?d - disc ?x - place) (clear ?x - place) (smaller ?d - disc ?x - place))
  (:action move
    :parameters (?d - disc ?from - place ?to - place)
    :precondition (and (on ?d ?from) (clear ?d) (clear ?to) (smaller ?d ?to) (not (= ?from ?to)))
    :effect (and (on ?d ?to) (clear ?from) (not (on ?d ?from)) (not (clear ?to)))))
