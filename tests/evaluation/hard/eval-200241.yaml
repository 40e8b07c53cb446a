# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200241, family mixed: 4 Guards (the oracle keeps at most 2 on time), 5 deliveries.
#   guard1: the first
#   guard2: keepable after guard1
#   guard3: clashes (overlapping, elsewhere) with guard2
#   guard4: clashes (overlapping, elsewhere) with guard2
name: eval-200241
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200241
duration: "26:14"
end_when_idle: true
robot: {start: p6, max_speed: 0.5}
requests:
  - {at: "00:46", id: guard1, guard: {area: p8, start: "04:49", duration: 222}}
  - {at: "03:34", id: msg2, deliver: {from: p2, to: p5}}
  - {at: "04:51", id: guard4, guard: {area: p4, start: "10:52", duration: 217}}
  - {at: "06:44", id: guard2, guard: {area: p3, start: "09:27", duration: 218}}
  - {at: "07:34", id: guard3, guard: {area: p1, start: "11:00", duration: 132}}
  - {at: "07:57", id: msg3, deliver: {from: p3, to: p7}}
  - {at: "08:19", id: msg4, deliver: {from: p3, to: p4}}
  - {at: "08:32", id: msg5, deliver: {from: p2, to: p4}}
  - {at: "09:06", id: msg1, deliver: {from: p5, to: p2}}
