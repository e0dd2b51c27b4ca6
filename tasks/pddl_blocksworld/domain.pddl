; Blocksworld on a fixed set of stacks (no table): the native Blocksworld task in PDDL.
; A stack's bottom is a `base`; a block sits on a base or on another block.
(define (domain blocksworld-stacks)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types place - object block base - place)
  (:predicates (on ?b - block ?x - place) (clear ?x - place))
  (:action move
    :parameters (?b - block ?from - place ?to - place)
    :precondition (and (on ?b ?from) (clear ?b) (clear ?to) (not (= ?b ?to)))
    :effect (and (on ?b ?to) (clear ?from) (not (on ?b ?from)) (not (clear ?to)))))
