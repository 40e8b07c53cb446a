# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200272, family mixed: 4 Guards (the oracle keeps at most 2 on time), 7 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (overlapping, elsewhere) with guard1, requested late
#   guard3: clashes (overlapping, elsewhere) with guard2, requested late
#   guard4: clashes (overlapping, elsewhere) with guard3
name: eval-200272
waypoints: "../../../maps/lab.waypoints.yaml"
seed: 200272
duration: "31:46"
end_when_idle: true
robot: {start: p9, max_speed: 0.5}
requests:
  - {at: "00:13", id: guard4, guard: {area: p10, start: "05:10", duration: 166}}
  - {at: "00:28", id: guard1, guard: {area: p9, start: "03:03", duration: 151}}
  - {at: "00:32", id: msg1, deliver: {from: p1, to: p2}}
  - {at: "01:08", id: guard2, guard: {area: p10, start: "03:31", duration: 157}}
  - {at: "01:19", id: msg6, deliver: {from: p1, to: p5}}
  - {at: "02:06", id: guard3, guard: {area: p4, start: "04:29", duration: 124}}
  - {at: "02:31", id: msg4, deliver: {from: p8, to: p7}}
  - {at: "02:40", id: msg5, deliver: {from: p2, to: p5}}
  - {at: "03:14", id: msg2, deliver: {from: p9, to: p1}}
  - {at: "07:06", id: msg3, deliver: {from: p10, to: p2}}
  - {at: "07:31", id: msg7, deliver: {from: p7, to: p9}}
