# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200281, family short-gaps: 3 Guards (the oracle keeps at most 1 on time), 5 deliveries.
#   guard1: the first
#   guard2: clashes (too far to reach in time) with guard1
#   guard3: clashes (too far to reach in time) with guard1, requested late
name: eval-200281
waypoints: "../../../maps/lab.waypoints.yaml"
seed: 200281
duration: "28:31"
end_when_idle: true
robot: {start: p3, max_speed: 0.5}
requests:
  - {at: "02:28", id: guard2, guard: {area: p5, start: "09:21", duration: 253}}
  - {at: "04:12", id: guard1, guard: {area: p10, start: "06:52", duration: 138}}
  - {at: "04:35", id: msg3, deliver: {from: p4, to: p3}}
  - {at: "07:17", id: guard3, guard: {area: p7, start: "09:49", duration: 146}}
  - {at: "09:13", id: msg1, deliver: {from: p6, to: p1}}
  - {at: "09:13", id: msg4, deliver: {from: p9, to: p1}}
  - {at: "09:14", id: msg5, deliver: {from: p4, to: p6}}
  - {at: "09:18", id: msg2, deliver: {from: p5, to: p8}}
