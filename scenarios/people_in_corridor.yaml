# People in the corridor: one walks it end to end and back, another stands
# in the middle of it for a minute. The robot carries a message from p1 to
# p7, the length of the corridor; Avoid takes over when someone is in the
# way, and Navigate plans around whoever blocks it.
name: people-in-corridor
waypoints: ../maps/office.waypoints.yaml
seed: 4
duration: "15:00"
end_when_idle: true
robot: {start: p1}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p1, to: p7}}
people:
  - {route: [[38, 10.4], [2, 9.6]], speed: 0.8, start: "0:00", loop: true}
  - {route: [{at: [18, 10.2], wait: 60}, [18, 10.2]], speed: 0.5, start: "0:40"}
