# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200231, family deliveries-before-guard: 4 Guards (the oracle keeps at most 2 on time), 8 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1, requested late
#   guard3: overlaps at the same area with guard2
#   guard4: clashes (too far to reach in time) with guard3
name: eval-200231
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200231
duration: "49:34"
end_when_idle: true
robot: {start: p5, max_speed: 0.5}
requests:
  - {at: "00:13", id: guard1, guard: {area: p4, start: "06:36", duration: 274}}
  - {at: "03:53", id: guard4, guard: {area: p9, start: "14:37", duration: 213}}
  - {at: "04:08", id: guard3, guard: {area: p6, start: "10:32", duration: 225}}
  - {at: "06:05", id: guard2, guard: {area: p6, start: "10:30", duration: 87}}
  - {at: "09:30", id: msg3, deliver: {from: p9, to: p3}}
  - {at: "09:34", id: msg8, deliver: {from: p3, to: p4}}
  - {at: "09:43", id: msg1, deliver: {from: p3, to: p10}}
  - {at: "09:52", id: msg6, deliver: {from: p6, to: p10}}
  - {at: "10:04", id: msg5, deliver: {from: p8, to: p1}}
  - {at: "10:15", id: msg2, deliver: {from: p1, to: p7}}
  - {at: "13:51", id: msg4, deliver: {from: p8, to: p7}}
  - {at: "13:51", id: msg7, deliver: {from: p10, to: p2}}
