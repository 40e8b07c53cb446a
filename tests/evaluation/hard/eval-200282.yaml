# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200282, family short-gaps: 4 Guards (the oracle keeps at most 3 on time), 6 deliveries.
#   guard1: the first
#   guard2: keepable after guard1
#   guard3: clashes (too far to reach in time) with guard2
#   guard4: clashes (too far to reach in time) with guard3
name: eval-200282
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200282
duration: "58:51"
end_when_idle: true
robot: {start: p8, max_speed: 0.5}
requests:
  - {at: "01:25", id: msg3, deliver: {from: p5, to: p6}}
  - {at: "01:33", id: guard1, guard: {area: p7, start: "08:03", duration: 181}}
  - {at: "02:01", id: msg5, deliver: {from: p6, to: p5}}
  - {at: "02:10", id: guard2, guard: {area: p9, start: "12:50", duration: 85}}
  - {at: "02:33", id: msg4, deliver: {from: p5, to: p10}}
  - {at: "03:10", id: guard3, guard: {area: p2, start: "14:59", duration: 216}}
  - {at: "07:30", id: msg1, deliver: {from: p8, to: p2}}
  - {at: "08:06", id: msg6, deliver: {from: p6, to: p3}}
  - {at: "09:08", id: guard4, guard: {area: p5, start: "19:22", duration: 289}}
  - {at: "09:18", id: msg2, deliver: {from: p5, to: p4}}
