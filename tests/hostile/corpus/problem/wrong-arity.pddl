; hostile: wrong arity
; expect: link
; at line: 6
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at c))))
