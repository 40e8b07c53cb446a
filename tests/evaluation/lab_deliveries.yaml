# Deliveries all over the second floor (maps/lab.waypoints.yaml): the
# simulator and the localizer drive every leg of the ring and into every
# room, with the planner on or off, and no collision.
name: lab-deliveries
waypoints: ../../maps/lab.waypoints.yaml
seed: 3
duration: "40:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p3, to: p6}}
  - {at: "0:10", id: msg2, deliver: {from: p9, to: p2}}
  - {at: "1:00", id: msg3, deliver: {from: p8, to: p4}}
  - {at: "2:00", id: msg4, deliver: {from: p10, to: p7}}
  - {at: "3:00", id: msg5, deliver: {from: p5, to: p1}}
