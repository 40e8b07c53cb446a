# A Guard requested too late to be reached on time, and a second one at the
# same place soon after (from the decision suite, seed 700163, short-notice).
# The planner gives guard1 up as a goal but does not cancel it: it stays
# open, below the plan (which does msg3 first), and fails at its end.
# guard2 is planned and kept on time; every delivery is done. (When guard1
# was cancelled, guard2 was too: 3 tasks of 5, against planner off's 4.)
name: late-guard
waypoints: ../../maps/office.waypoints.yaml
seed: 700163
duration: "18:59"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "03:33", id: guard1, guard: {area: p6, start: "04:34", duration: 237}}
  - {at: "04:21", id: msg3, deliver: {from: p5, to: p4}}
  - {at: "04:32", id: guard2, guard: {area: p6, start: "05:27", duration: 97}}
  - {at: "07:36", id: msg1, deliver: {from: p7, to: p4}}
  - {at: "08:43", id: msg2, deliver: {from: p7, to: p5}}
