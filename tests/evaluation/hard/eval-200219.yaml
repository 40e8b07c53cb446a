# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200219, family overlap-same-place: 3 Guards (the oracle keeps at most 2 on time), 5 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: keepable after guard2
name: eval-200219
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200219
duration: "57:14"
end_when_idle: true
robot: {start: p8, max_speed: 0.5}
requests:
  - {at: "00:20", id: msg5, deliver: {from: p9, to: p6}}
  - {at: "00:37", id: msg1, deliver: {from: p5, to: p9}}
  - {at: "01:42", id: msg2, deliver: {from: p7, to: p4}}
  - {at: "01:58", id: guard1, guard: {area: p6, start: "11:38", duration: 64}}
  - {at: "02:15", id: guard2, guard: {area: p1, start: "11:38", duration: 156}}
  - {at: "10:00", id: guard3, guard: {area: p4, start: "17:50", duration: 242}}
  - {at: "10:00", id: msg3, deliver: {from: p10, to: p1}}
  - {at: "10:00", id: msg4, deliver: {from: p7, to: p4}}
