# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200286, family comes-back: 3 Guards (the oracle keeps at most 2 on time), 2 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: keepable after guard2
name: eval-200286
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200286
duration: "16:30"
end_when_idle: true
robot: {start: p3, max_speed: 0.5}
requests:
  - {at: "01:46", id: guard1, guard: {area: p3, start: "06:55", duration: 274}}
  - {at: "01:59", id: guard2, guard: {area: p1, start: "07:20", duration: 80}}
  - {at: "04:52", id: msg1, deliver: {from: p2, to: p5}}
  - {at: "06:16", id: msg2, deliver: {from: p4, to: p1}}
  - {at: "07:51", id: guard3, guard: {area: p2, start: "10:24", duration: 90}}
