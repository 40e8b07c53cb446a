(define (problem tiny-1) (:domain tiny-temporal)
  (:objects a b - place)
  (:init (at a) (link a b))
  (:goal (at b)))
