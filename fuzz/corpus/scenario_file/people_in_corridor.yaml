# People in the way: one walks the corridor end to end and back; another
# stands in the doorway of office S1 for the first 40 seconds, then walks
# off down the corridor. The robot carries a message from p1 to p7, the
# length of the corridor: Avoid stops it at the doorway, Navigate plans
# again, and Goto steers around the walker.
name: people-in-corridor
seed: 4
duration: "15:00"
end_when_idle: true
robot: {start: p1}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p1, to: p7}}
people:
  - {route: [[38, 10.4], [2, 9.6]], speed: 0.8, start: "0:00", loop: true}
  - {route: [{at: [3.25, 8.6], wait: 40}, [12, 10], [30, 10]], speed: 0.6, start: "0:00"}
