; hostile: problem not domain
; expect: domain
; at line: 4
(define (problem p) (:domain hostile) (:objects a - place) (:init) (:goal (and)))
