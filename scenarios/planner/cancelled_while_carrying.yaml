# The delivery whose message the robot carries is cancelled. The robot is
# then free for the other tasks: the planner's state must not go on saying
# the message is on board, which once left no delivery possible and made the
# planner cancel every goal.
name: cancelled-while-carrying
waypoints: ../../maps/office.waypoints.yaml
seed: 12
duration: "25:00"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p3, to: p7}}
  - {at: "0:05", id: msg2, deliver: {from: p2, to: p5}}
  - {at: "0:10", id: guard1, guard: {area: p8, start: "9:00", duration: 120}}
  - {at: "1:10", cancel: msg1}
