; hostile: unknown object type
; expect: planet
; at line: 5
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - planet)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at c))))
