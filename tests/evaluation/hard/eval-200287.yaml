# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200287, family comes-back: 3 Guards (the oracle keeps at most 2 on time), 4 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: keepable after guard2
name: eval-200287
waypoints: "../../../maps/lab.waypoints.yaml"
seed: 200287
duration: "22:20"
end_when_idle: true
robot: {start: p7, max_speed: 0.5}
requests:
  - {at: "00:43", id: guard1, guard: {area: p9, start: "05:08", duration: 276}}
  - {at: "00:54", id: guard2, guard: {area: p6, start: "06:00", duration: 70}}
  - {at: "01:58", id: msg1, deliver: {from: p3, to: p4}}
  - {at: "03:18", id: msg3, deliver: {from: p2, to: p1}}
  - {at: "04:08", id: msg4, deliver: {from: p7, to: p8}}
  - {at: "06:28", id: guard3, guard: {area: p8, start: "08:45", duration: 63}}
  - {at: "09:07", id: msg2, deliver: {from: p10, to: p8}}
