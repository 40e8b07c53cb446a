# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200277, family overlap-same-place: 4 Guards (the oracle keeps at most 4 on time), 7 deliveries.
#   guard1: the first, requested late
#   guard2: overlaps at the same area with guard1, requested late
#   guard3: keepable after guard2
#   guard4: overlaps at the same area with guard3
name: eval-200277
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200277
duration: "35:08"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
requests:
  - {at: "00:22", id: msg7, deliver: {from: p6, to: p8}}
  - {at: "01:29", id: msg2, deliver: {from: p7, to: p8}}
  - {at: "01:35", id: guard1, guard: {area: p1, start: "04:05", duration: 188}}
  - {at: "02:41", id: msg6, deliver: {from: p3, to: p7}}
  - {at: "03:46", id: msg3, deliver: {from: p5, to: p2}}
  - {at: "04:22", id: guard2, guard: {area: p1, start: "06:44", duration: 205}}
  - {at: "05:16", id: msg1, deliver: {from: p8, to: p3}}
  - {at: "06:02", id: msg5, deliver: {from: p8, to: p3}}
  - {at: "07:15", id: guard4, guard: {area: p5, start: "12:45", duration: 243}}
  - {at: "07:38", id: msg4, deliver: {from: p1, to: p2}}
  - {at: "08:28", id: guard3, guard: {area: p5, start: "11:04", duration: 138}}
