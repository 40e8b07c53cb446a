# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200247, family overlap-same-place: 4 Guards (the oracle keeps at most 3 on time), 6 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: overlaps at the same area with guard1
#   guard4: keepable after guard3
name: eval-200247
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200247
duration: "29:53"
end_when_idle: true
robot: {start: p2, max_speed: 0.5}
requests:
  - {at: "00:00", id: guard3, guard: {area: p7, start: "04:31", duration: 76}}
  - {at: "00:39", id: guard1, guard: {area: p7, start: "03:11", duration: 148}}
  - {at: "01:25", id: guard2, guard: {area: p8, start: "04:18", duration: 176}}
  - {at: "01:53", id: msg3, deliver: {from: p3, to: p5}}
  - {at: "02:53", id: guard4, guard: {area: p3, start: "07:18", duration: 242}}
  - {at: "03:31", id: msg1, deliver: {from: p8, to: p7}}
  - {at: "05:36", id: msg5, deliver: {from: p1, to: p7}}
  - {at: "07:15", id: msg2, deliver: {from: p2, to: p1}}
  - {at: "07:18", id: msg4, deliver: {from: p4, to: p3}}
  - {at: "07:18", id: msg6, deliver: {from: p5, to: p3}}
