; hostile: til negative
; expect: cannot happen before time 0
; at line: 6
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c) (at -5 (at b)) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at c))))
