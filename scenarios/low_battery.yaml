# A low battery: the robot starts just above Survive's threshold with a
# small battery. On the way to its Guard the battery runs low; Survive adds
# a Recharge that preempts everything, the robot charges at the dock, then
# goes back to work.
name: low-battery
waypoints: ../maps/office.waypoints.yaml
seed: 6
duration: "30:00"
end_when_idle: true
robot: {start: p5, battery: 0.26, battery_wh: 10}
requests:
  - {at: "0:05", id: guard1, guard: {area: p7, start: "14:00", duration: 60}}
  - {at: "0:05", id: msg1, deliver: {from: p2, to: p8}}
