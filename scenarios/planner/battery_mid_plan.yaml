# A battery that runs low in the middle of a plan. The planner has the
# robot deliver two messages; on the way the battery falls below Survive's
# threshold, a Recharge preempts everything (the planner stands back), the
# robot charges at the dock, and the plan resumes from where it is.
name: battery-mid-plan
waypoints: ../../maps/office.waypoints.yaml
seed: 9
duration: "40:00"
end_when_idle: true
robot: {start: p5, battery: 0.26, battery_wh: 10}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p2, to: p8}}
  - {at: "0:05", id: msg2, deliver: {from: p3, to: p7}}
