; hostile: no goal
; expect: goal
; at line: -
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (distance b c) 3)))
