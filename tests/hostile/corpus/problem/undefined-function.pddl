; hostile: undefined function
; expect: length
; at line: 6
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (length b c) 3))
  (:goal (and (at c))))
