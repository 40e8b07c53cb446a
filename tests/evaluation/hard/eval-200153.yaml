# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200153, family mixed: 4 Guards (the oracle keeps at most 1 on time), 4 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: clashes (overlapping, elsewhere) with guard2
#   guard4: clashes (overlapping, elsewhere) with guard2
name: eval-200153
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200153
duration: "36:27"
end_when_idle: true
robot: {start: p6, max_speed: 0.5}
requests:
  - {at: "00:47", id: msg2, deliver: {from: p3, to: p8}}
  - {at: "01:23", id: msg3, deliver: {from: p6, to: p10}}
  - {at: "01:40", id: guard4, guard: {area: p10, start: "13:52", duration: 100}}
  - {at: "01:48", id: guard3, guard: {area: p4, start: "13:43", duration: 272}}
  - {at: "03:50", id: guard2, guard: {area: p8, start: "12:19", duration: 143}}
  - {at: "06:33", id: guard1, guard: {area: p9, start: "11:01", duration: 159}}
  - {at: "10:00", id: msg1, deliver: {from: p6, to: p10}}
  - {at: "10:00", id: msg4, deliver: {from: p7, to: p3}}
