# hostile: request a scalar
# expect: request
# at line: 13
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - msg1
