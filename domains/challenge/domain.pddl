; The AAAI Robot Challenge day (applications/challenge.yaml): a robot at a
; conference registers at the desk while it is open, gives a talk in a room
; at a set time, carries messages and guards areas, on a battery that it
; recharges inside the plan.
;
; The battery is a fluent, its state of charge between 0 and 1. Travel
; drains it by the distance; the dock refills it at a rate, to full. No move
; starts unless it leaves the reserve, so the planner schedules charging
; where it costs the least instead of the robot running low and Survive
; preempting it at the last moment. What the robot draws standing (at a
; task, or waiting) is left to the reserve: the model counts travel only.
;
; As in the paper's domain, time zero is now; windows are timed initial
; literals; the robot does one thing at a time (idle) and carries up to
; (capacity ?r) messages at once ((carried ?r) on board).
(define (domain challenge)
  (:requirements :typing :negative-preconditions :durative-actions :numeric-fluents :timed-initial-literals)
  (:types robot waypoint message guard talk registration)
  (:predicates
    (at ?r - robot ?p - waypoint)
    (idle ?r - robot)
    (fresh ?r - robot)
    (charged ?r - robot)
    (dock ?p - waypoint)
    (carrying ?r - robot ?m - message)
    (message-at ?m - message ?p - waypoint)
    (message-for ?m - message ?p - waypoint)
    (delivered ?m - message)
    (guard-at ?g - guard ?p - waypoint)
    (guard-open ?g - guard)
    (guarded ?g - guard)
    (talk-in ?t - talk ?p - waypoint)
    (talk-open ?t - talk)
    (talk-given ?t - talk)
    (desk-at ?k - registration ?p - waypoint)
    (desk-open ?k - registration)
    (registered ?k - registration))
  (:functions
    (distance ?from ?to - waypoint)
    (speed ?r - robot)
    (battery ?r - robot)
    (carried ?r - robot)
    (capacity ?r - robot)
    (reserve)
    (to-dock ?p - waypoint)
    (dock-factor)
    (dock-reserve)
    (drain-per-metre)
    (charge-rate)
    (message-time)
    (register-time)
    (guard-duration ?g - guard)
    (talk-duration ?t - talk)
    (travelled))

  (:durative-action goto
    :parameters (?r - robot ?from ?to - waypoint)
    :duration (= ?duration (/ (distance ?from ?to) (speed ?r)))
    :condition (and (at start (at ?r ?from))
                    (at start (idle ?r))
                    (at start (not (= ?from ?to)))
                    (at start (>= (battery ?r) (+ (reserve) (* (drain-per-metre) (distance ?from ?to)))))
                    (at start (>= (battery ?r) (+ (dock-reserve) (* (drain-per-metre)
                                                                    (+ (distance ?from ?to)
                                                                       (* (dock-factor) (to-dock ?to))))))))
    :effect (and (at start (not (at ?r ?from)))
                 (at start (not (idle ?r)))
                 (at start (not (fresh ?r)))
                 (at start (decrease (battery ?r) (* (drain-per-metre) (distance ?from ?to))))
                 (at end (at ?r ?to))
                 (at end (idle ?r))
                 (at end (increase (travelled) (distance ?from ?to)))))

  ; To the dock on the reserve: when what is left at the start of the plan
  ; no longer keeps the reserve on the way, the one move still allowed is
  ; the plan's first, to charge (with more than the trip takes), so that a
  ; low battery plans the charge first instead of leaving no plan at all.
  ; (fresh ?r) holds until the robot first moves: no plan spends the
  ; reserve on purpose.
  (:durative-action goto-dock
    :parameters (?r - robot ?from ?to - waypoint)
    :duration (= ?duration (/ (distance ?from ?to) (speed ?r)))
    :condition (and (at start (at ?r ?from))
                    (at start (idle ?r))
                    (at start (fresh ?r))
                    (at start (dock ?to))
                    (at start (not (= ?from ?to)))
                    (at start (< (battery ?r) (+ (reserve) (* (drain-per-metre) (distance ?from ?to)))))
                    (at start (> (battery ?r) (* (drain-per-metre) (distance ?from ?to)))))
    :effect (and (at start (not (at ?r ?from)))
                 (at start (not (idle ?r)))
                 (at start (not (fresh ?r)))
                 (at start (decrease (battery ?r) (* (drain-per-metre) (distance ?from ?to))))
                 (at end (at ?r ?to))
                 (at end (idle ?r))
                 (at end (increase (travelled) (distance ?from ?to)))))

  ; To full, from whatever is left; only worth it below 90 %. (charged ?r)
  ; is for a plan that charges in time it would otherwise wait (the
  ; application's spare_time).
  (:durative-action charge
    :parameters (?r - robot ?p - waypoint)
    :duration (= ?duration (/ (- 1 (battery ?r)) (charge-rate)))
    :condition (and (at start (at ?r ?p))
                    (at start (dock ?p))
                    (at start (idle ?r))
                    (at start (<= (battery ?r) 0.9))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at end (assign (battery ?r) 1))
                 (at end (charged ?r))
                 (at end (idle ?r))))

  (:durative-action register
    :parameters (?r - robot ?k - registration ?p - waypoint)
    :duration (= ?duration (register-time))
    :condition (and (at start (at ?r ?p))
                    (at start (idle ?r))
                    (at start (desk-at ?k ?p))
                    (at start (desk-open ?k))
                    (at start (not (registered ?k)))
                    (over all (desk-open ?k))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at end (registered ?k))
                 (at end (idle ?r))))

  (:durative-action give-talk
    :parameters (?r - robot ?t - talk ?p - waypoint)
    :duration (= ?duration (talk-duration ?t))
    :condition (and (at start (at ?r ?p))
                    (at start (idle ?r))
                    (at start (talk-in ?t ?p))
                    (at start (talk-open ?t))
                    (at start (not (talk-given ?t)))
                    (over all (talk-open ?t))
                    (over all (at ?r ?p)))
    :effect (and (at start (not (idle ?r)))
                 (at end (talk-given ?t))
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
                 (at end (idle ?r))))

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
                 (at end (idle ?r)))))
