; The planning model of Beaudry et al. (2005), "Reactive Planning in a
; Motivated Behavioral Architecture": waypoints with the shortest-path
; distance between every pair, the robot's average speed, and the operators
; Goto, Guard, Get-Message and Give-Message.
;
; Time zero is "now": the problem generator re-bases every absolute time to
; the moment of planning, so the current time is the start of the plan.
; A Guard happens inside its time window, which timed initial literals open
; (at the requested time) and close (when the robot could no longer finish
; it in time). The robot does one thing at a time (idle) and carries up to
; (capacity ?r) messages at once ((carried ?r) on board): the application
; says how many. The metric minimises total time, with the distance
; travelled as a secondary term.
(define (domain mba)
  (:requirements :typing :negative-preconditions :equality :durative-actions :numeric-fluents
                 :timed-initial-literals)
  (:types robot waypoint message guard)
  (:predicates
    (at ?r - robot ?p - waypoint)
    (idle ?r - robot)
    (carrying ?r - robot ?m - message)
    (message-at ?m - message ?p - waypoint)
    (message-for ?m - message ?p - waypoint)
    (delivered ?m - message)
    (guard-at ?g - guard ?p - waypoint)
    (guard-open ?g - guard)
    (guarded ?g - guard))
  (:functions
    (distance ?from ?to - waypoint)
    (speed ?r - robot)
    (message-time)
    (guard-duration ?g - guard)
    (carried ?r - robot)
    (capacity ?r - robot)
    (travelled))

  (:durative-action goto
    :parameters (?r - robot ?from ?to - waypoint)
    :duration (= ?duration (/ (distance ?from ?to) (speed ?r)))
    :condition (and (at start (at ?r ?from))
                    (at start (idle ?r))
                    (at start (not (= ?from ?to))))
    :effect (and (at start (not (at ?r ?from)))
                 (at start (not (idle ?r)))
                 (at end (at ?r ?to))
                 (at end (idle ?r))
                 (at end (increase (travelled) (distance ?from ?to)))))

  (:durative-action get-message
    :parameters (?r - robot ?m - message ?p - waypoint)
    :duration (= ?duration (message-time))
    :condition (and (at start (at ?r ?p))
                    (at start (idle ?r))
                    (at start (< (carried ?r) (capacity ?r)))
                    (at start (message-at ?m ?p))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at start (increase (carried ?r) 1))
                 (at start (not (message-at ?m ?p)))
                 (at end (carrying ?r ?m))
                 (at end (idle ?r))))

  (:durative-action give-message
    :parameters (?r - robot ?m - message ?p - waypoint)
    :duration (= ?duration (message-time))
    :condition (and (at start (at ?r ?p))
                    (at start (idle ?r))
                    (at start (carrying ?r ?m))
                    (at start (message-for ?m ?p))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at start (not (carrying ?r ?m)))
                 (at end (delivered ?m))
                 (at end (decrease (carried ?r) 1))
                 (at end (idle ?r))))

  (:durative-action guard
    :parameters (?r - robot ?g - guard ?p - waypoint)
    :duration (= ?duration (guard-duration ?g))
    :condition (and (at start (at ?r ?p))
                    (at start (idle ?r))
                    (at start (guard-at ?g ?p))
                    (at start (guard-open ?g))
                    (at start (not (guarded ?g)))
                    (over all (guard-open ?g))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at end (guarded ?g))
                 (at end (idle ?r)))))
