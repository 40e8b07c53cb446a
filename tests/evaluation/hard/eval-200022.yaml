# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200022, family burst: 4 Guards (the oracle keeps at most 3 on time), 7 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: overlaps at the same area with guard2, requested late
#   guard4: keepable after guard3, requested late
name: eval-200022
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200022
duration: "34:26"
end_when_idle: true
robot: {start: p8, max_speed: 0.5}
requests:
  - {at: "00:34", id: guard1, guard: {area: p3, start: "02:52", duration: 226}}
  - {at: "00:34", id: guard2, guard: {area: p1, start: "05:55", duration: 175}}
  - {at: "00:34", id: guard3, guard: {area: p1, start: "07:17", duration: 122}}
  - {at: "00:34", id: guard4, guard: {area: p8, start: "11:22", duration: 62}}
  - {at: "00:34", id: msg1, deliver: {from: p5, to: p2}}
  - {at: "00:34", id: msg4, deliver: {from: p8, to: p5}}
  - {at: "00:34", id: msg5, deliver: {from: p4, to: p7}}
  - {at: "00:34", id: msg7, deliver: {from: p5, to: p1}}
  - {at: "06:00", id: msg2, deliver: {from: p2, to: p7}}
  - {at: "06:00", id: msg3, deliver: {from: p5, to: p6}}
  - {at: "06:00", id: msg6, deliver: {from: p4, to: p2}}
