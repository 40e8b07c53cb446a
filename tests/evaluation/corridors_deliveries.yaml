# Deliveries all over the floor of long corridors (maps/corridors.waypoints.yaml):
# the simulator and the localizer drive both 60 m corridors end to end, the
# cross corridor and into every room, with the planner on or off, and no
# collision.
name: corridors-deliveries
waypoints: ../../maps/corridors.waypoints.yaml
seed: 3
duration: "60:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.4}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p2, to: p9}}
  - {at: "0:10", id: msg2, deliver: {from: p5, to: p10}}
  - {at: "1:00", id: msg3, deliver: {from: p7, to: p4}}
  - {at: "2:00", id: msg4, deliver: {from: p6, to: p3}}
  - {at: "3:00", id: msg5, deliver: {from: p8, to: p1}}
