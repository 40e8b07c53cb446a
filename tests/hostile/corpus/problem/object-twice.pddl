; hostile: object twice
; expect: a
; at line: 5
(define (problem hostile-1) (:domain hostile)
  (:objects a b c a - place)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at c))))
