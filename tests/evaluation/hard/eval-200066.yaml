# One of the 20 hardest of the 300 scenarios of docs/PERFORMANCE.md (issue
# #30), kept as a test (DecisionQuality.TheHardestScenarios). Generated from
# seed 200066, family overlap-elsewhere: 4 Guards (the oracle keeps at most 1 on time), 7 deliveries.
#   guard1: the first
#   guard2: clashes (overlapping, elsewhere) with guard1
#   guard3: clashes (overlapping, elsewhere) with guard1
#   guard4: clashes (overlapping, elsewhere) with guard1
name: eval-200066
waypoints: "../../../maps/corridors.waypoints.yaml"
seed: 200066
duration: "50:13"
end_when_idle: true
robot: {start: p3, max_speed: 0.5}
requests:
  - {at: "00:02", id: msg7, deliver: {from: p1, to: p10}}
  - {at: "01:20", id: guard4, guard: {area: p6, start: "12:37", duration: 250}}
  - {at: "03:46", id: guard1, guard: {area: p8, start: "09:41", duration: 290}}
  - {at: "04:01", id: guard2, guard: {area: p3, start: "11:29", duration: 130}}
  - {at: "04:43", id: msg5, deliver: {from: p6, to: p10}}
  - {at: "05:19", id: msg1, deliver: {from: p8, to: p6}}
  - {at: "05:25", id: msg4, deliver: {from: p6, to: p8}}
  - {at: "06:53", id: guard3, guard: {area: p9, start: "12:29", duration: 157}}
  - {at: "07:18", id: msg3, deliver: {from: p4, to: p1}}
  - {at: "07:55", id: msg2, deliver: {from: p9, to: p8}}
  - {at: "08:33", id: msg6, deliver: {from: p9, to: p2}}
