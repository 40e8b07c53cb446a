# hostile: requests not a list
# expect: requests
# at line: 11
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests: 3
