# A plan that cannot make progress: the door of office S4, where the first
# message waits, stays closed for eight minutes. The plan's Goto to p3 fails
# as the robot finds the door shut, and times out again on the same plan:
# the plan is stalled, Plan stands back (a plan_stalled event says why) and
# Select Task drives, as it would with the planner off: it too tries p3, the
# nearest, until the door opens. The message got there is the next event
# that gives Plan reason to plan again, and both deliveries are done.
name: stalled-plan
waypoints: ../../maps/office.waypoints.yaml
seed: 14
duration: "30:00"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p3, to: p7}}
  - {at: "0:05", id: msg2, deliver: {from: p2, to: p5}}
doors:
  - {segment: [22.25, 8.5, 23.25, 8.5], closed: [["0:00", "8:00"]]}
