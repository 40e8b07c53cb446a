; hostile: goal variable
; expect: ?x
; at line: 7
(define (problem hostile-1) (:domain hostile)
  (:objects a b c - place)
  (:init (at a) (link a b) (link b c) (= (distance a b) 2) (= (distance b c) 3))
  (:goal (and (at ?x))))
