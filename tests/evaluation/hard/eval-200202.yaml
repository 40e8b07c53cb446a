# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200202, family burst: 4 Guards (the oracle keeps at most 2 on time), 2 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: clashes (too far to reach in time) with guard2
#   guard4: clashes (overlapping, elsewhere) with guard3
name: eval-200202
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200202
duration: "20:57"
end_when_idle: true
robot: {start: p8, max_speed: 0.5}
requests:
  - {at: "01:55", id: guard1, guard: {area: p1, start: "05:18", duration: 88}}
  - {at: "01:55", id: guard2, guard: {area: p8, start: "06:11", duration: 293}}
  - {at: "01:55", id: guard3, guard: {area: p2, start: "11:29", duration: 201}}
  - {at: "01:55", id: guard4, guard: {area: p1, start: "13:04", duration: 78}}
  - {at: "01:55", id: msg1, deliver: {from: p3, to: p1}}
  - {at: "01:55", id: msg2, deliver: {from: p2, to: p3}}
