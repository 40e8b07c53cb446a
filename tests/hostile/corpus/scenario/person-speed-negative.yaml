# hostile: person speed negative
# expect: speed
# at line: 15
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - {at: "2:30", id: msg1, deliver: {from: p3, to: p8}}
people:
  - {route: [[38, 10.4], [2, 9.6]], speed: -0.8, start: "0:00", loop: true}
doors:
  - {segment: [22.25, 8.5, 23.25, 8.5], closed: [["0:00", "5:00"]]}
