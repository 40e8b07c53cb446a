# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200184, family overlap-elsewhere: 4 Guards (the oracle keeps at most 2 on time), 3 deliveries.
#   guard1: the first, requested late
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: clashes (overlapping, elsewhere) with guard2, requested late
#   guard4: clashes (overlapping, elsewhere) with guard3
name: eval-200184
waypoints: "../../../maps/office.waypoints.yaml"
seed: 200184
duration: "16:21"
end_when_idle: true
robot: {start: p6, max_speed: 0.5}
requests:
  - {at: "00:23", id: guard2, guard: {area: p3, start: "03:35", duration: 150}}
  - {at: "00:36", id: guard1, guard: {area: p8, start: "02:59", duration: 91}}
  - {at: "00:57", id: guard4, guard: {area: p7, start: "05:59", duration: 214}}
  - {at: "02:02", id: msg3, deliver: {from: p7, to: p2}}
  - {at: "02:13", id: guard3, guard: {area: p2, start: "04:46", duration: 249}}
  - {at: "07:54", id: msg2, deliver: {from: p3, to: p8}}
  - {at: "08:38", id: msg1, deliver: {from: p4, to: p6}}
