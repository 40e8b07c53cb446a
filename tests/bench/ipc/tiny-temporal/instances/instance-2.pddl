(define (problem tiny-2) (:domain tiny-temporal)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c))
  (:goal (at c)))
