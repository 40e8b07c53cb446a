# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200215, family overlap-elsewhere: 4 Guards (the oracle keeps at most 2 on time), 6 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1, requested late
#   guard3: clashes (overlapping, elsewhere) with guard2, requested late
#   guard4: clashes (overlapping, elsewhere) with guard3
name: eval-200215
waypoints: "../../../maps/lab.waypoints.yaml"
seed: 200215
duration: "30:32"
end_when_idle: true
robot: {start: p3, max_speed: 0.5}
requests:
  - {at: "00:26", id: guard1, guard: {area: p1, start: "03:32", duration: 114}}
  - {at: "01:08", id: guard4, guard: {area: p5, start: "06:28", duration: 226}}
  - {at: "01:38", id: msg6, deliver: {from: p4, to: p1}}
  - {at: "02:26", id: guard2, guard: {area: p10, start: "04:59", duration: 135}}
  - {at: "02:39", id: guard3, guard: {area: p2, start: "05:16", duration: 262}}
  - {at: "02:55", id: msg2, deliver: {from: p10, to: p7}}
  - {at: "06:41", id: msg1, deliver: {from: p1, to: p6}}
  - {at: "07:39", id: msg3, deliver: {from: p1, to: p2}}
  - {at: "08:50", id: msg4, deliver: {from: p8, to: p1}}
  - {at: "09:59", id: msg5, deliver: {from: p9, to: p10}}
