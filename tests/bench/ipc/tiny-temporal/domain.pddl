; A set in the potassco/pddl-instances layout, for bench_ipc's report test:
; one durative action that moves a robot along a link.
(define (domain tiny-temporal)
  (:requirements :typing :durative-actions)
  (:types place)
  (:predicates (at ?p - place) (link ?a ?b - place))
  (:durative-action go
    :parameters (?a ?b - place)
    :duration (= ?duration 2)
    :condition (and (at start (at ?a)) (over all (link ?a ?b)))
    :effect (and (at start (not (at ?a))) (at end (at ?b)))))
