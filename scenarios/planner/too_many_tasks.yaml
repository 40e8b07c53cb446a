# More than fits in the time: two Guards at the ends of the floor whose
# periods overlap, and a delivery. No plan does both Guards; the planner
# keeps the more valuable one (guard1, priority 20, over guard2's default
# 10), sets guard2 aside saying why, gives it up when its period begins
# with the robot away (leaving it to the others, below the plan: it fails
# when its period ends), and does the rest on time.
name: too-many-tasks
waypoints: ../../maps/office.waypoints.yaml
seed: 8
duration: "20:00"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:05", id: guard1, guard: {area: p1, start: "2:30", duration: 120, priority: 20}}
  - {at: "0:05", id: guard2, guard: {area: p7, start: "3:30", duration: 60}}
  - {at: "0:05", id: msg1, deliver: {from: p2, to: p8}}
