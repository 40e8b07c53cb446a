; hostile: wrong domain
; expect: other
; at line: 4
(define (problem hostile-1) (:domain other)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at c))))
