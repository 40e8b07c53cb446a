# hostile: planner settings with no Plan motivation
# expect: the architecture has no Plan motivation
# at line: 11
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
architecture: {motivations: [Survive, Obey, Navigate]}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - {at: "2:30", id: msg1, deliver: {from: p3, to: p8}}
