# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200042, family short-gaps: 4 Guards (the oracle keeps at most 2 on time), 6 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (too far to reach in time) with guard1, requested late
#   guard3: keepable after guard2
#   guard4: clashes (too far to reach in time) with guard2
name: eval-200042
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200042
duration: "47:13"
end_when_idle: true
robot: {start: p3, max_speed: 0.5}
requests:
  - {at: "00:19", id: msg3, deliver: {from: p1, to: p4}}
  - {at: "00:50", id: msg6, deliver: {from: p8, to: p2}}
  - {at: "01:41", id: guard1, guard: {area: p10, start: "06:02", duration: 212}}
  - {at: "02:41", id: msg1, deliver: {from: p10, to: p3}}
  - {at: "03:03", id: guard3, guard: {area: p2, start: "14:43", duration: 152}}
  - {at: "03:59", id: msg5, deliver: {from: p4, to: p10}}
  - {at: "05:54", id: guard4, guard: {area: p8, start: "14:03", duration: 77}}
  - {at: "07:05", id: guard2, guard: {area: p5, start: "11:20", duration: 96}}
  - {at: "08:31", id: msg2, deliver: {from: p10, to: p1}}
  - {at: "09:49", id: msg4, deliver: {from: p2, to: p1}}
