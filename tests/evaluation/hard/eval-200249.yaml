# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200249, family overlap-same-place: 3 Guards (the oracle keeps at most 3 on time), 7 deliveries.
#   guard1: the first
#   guard2: keepable after guard1
#   guard3: overlaps at the same area with guard2
name: eval-200249
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200249
duration: "58:17"
end_when_idle: true
robot: {start: p5, max_speed: 0.5}
requests:
  - {at: "00:07", id: msg2, deliver: {from: p8, to: p7}}
  - {at: "02:32", id: msg7, deliver: {from: p9, to: p4}}
  - {at: "02:40", id: guard1, guard: {area: p9, start: "09:10", duration: 135}}
  - {at: "02:52", id: msg3, deliver: {from: p9, to: p8}}
  - {at: "05:01", id: guard2, guard: {area: p4, start: "14:40", duration: 146}}
  - {at: "05:36", id: msg6, deliver: {from: p3, to: p1}}
  - {at: "07:21", id: guard3, guard: {area: p4, start: "15:01", duration: 127}}
  - {at: "09:26", id: msg4, deliver: {from: p8, to: p4}}
  - {at: "09:42", id: msg1, deliver: {from: p10, to: p1}}
  - {at: "09:46", id: msg5, deliver: {from: p4, to: p5}}
