# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200124, family overlap-elsewhere: 4 Guards (the oracle keeps at most 1 on time), 3 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (overlapping, elsewhere) with guard1, requested late
#   guard3: clashes (overlapping, elsewhere) with guard2
#   guard4: clashes (overlapping, elsewhere) with guard3
name: eval-200124
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200124
duration: "16:30"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
requests:
  - {at: "00:23", id: guard1, guard: {area: p4, start: "02:48", duration: 125}}
  - {at: "00:37", id: guard3, guard: {area: p3, start: "03:28", duration: 150}}
  - {at: "00:38", id: guard2, guard: {area: p2, start: "02:53", duration: 117}}
  - {at: "00:48", id: guard4, guard: {area: p5, start: "03:36", duration: 63}}
  - {at: "01:37", id: msg3, deliver: {from: p6, to: p2}}
  - {at: "02:45", id: msg2, deliver: {from: p5, to: p6}}
  - {at: "05:26", id: msg1, deliver: {from: p5, to: p3}}
