# hostile: planner priority of a task type the application lacks
# expect: has no task type 'Patrol'
# at line: 10
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true, priorities: {Patrol: 3}}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - {at: "2:30", id: msg1, deliver: {from: p3, to: p8}}
