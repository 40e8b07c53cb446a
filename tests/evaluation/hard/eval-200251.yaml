# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200251, family short-gaps: 4 Guards (the oracle keeps at most 3 on time), 3 deliveries.
#   guard1: the first, requested late
#   guard2: keepable after guard1
#   guard3: keepable after guard2
#   guard4: clashes (too far to reach in time) with guard3
name: eval-200251
waypoints: "../../../maps/lab.waypoints.yaml"
seed: 200251
duration: "31:44"
end_when_idle: true
robot: {start: p8, max_speed: 0.5}
requests:
  - {at: "01:59", id: guard2, guard: {area: p3, start: "11:12", duration: 178}}
  - {at: "05:58", id: guard1, guard: {area: p6, start: "08:32", duration: 82}}
  - {at: "06:08", id: msg2, deliver: {from: p3, to: p7}}
  - {at: "06:15", id: msg3, deliver: {from: p9, to: p8}}
  - {at: "08:43", id: guard3, guard: {area: p1, start: "14:58", duration: 150}}
  - {at: "08:59", id: guard4, guard: {area: p6, start: "17:57", duration: 169}}
  - {at: "09:54", id: msg1, deliver: {from: p1, to: p9}}
