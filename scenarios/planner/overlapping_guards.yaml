# Two Guards at the conference room whose periods overlap, and a delivery
# between them and after. The robot does one thing at a time, but standing
# at p6 keeps both Guards: the planner plans them as one stay over the
# union of their periods, and nothing is cancelled.
name: overlapping-guards
waypoints: ../../maps/office.waypoints.yaml
seed: 11
duration: "25:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:10", id: guard1, guard: {area: p6, start: "3:30", duration: 180}}
  - {at: "0:20", id: guard2, guard: {area: p6, start: "5:00", duration: 180}}
  - {at: "0:30", id: msg1, deliver: {from: p8, to: p2}}
