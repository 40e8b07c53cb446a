; hostile: unknown type
; expect: planet
; at line: 10
(define (domain hostile)
  (:requirements :strips :typing :durative-actions :numeric-fluents :timed-initial-literals)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place))
  (:functions (distance ?a ?b - place))
  (:durative-action move
    :parameters (?a ?b - planet)
    :duration (= ?duration (distance ?a ?b))
    :condition (and (at start (at ?a)) (over all (link ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))
