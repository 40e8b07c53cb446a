# Requests that arrive while the robot is between waypoints, on its way
# down the corridor. The planner's state is where the robot is, its pose as
# a place of its own: plans begin with the move from there, never with an
# action "at" the nearest waypoint the robot is not at (which once froze
# the robot until the end of the run).
name: request-on-the-way
waypoints: ../../maps/office.waypoints.yaml
seed: 13
duration: "25:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:05", id: msg1, deliver: {from: p7, to: p5}}
  - {at: "0:45", id: guard1, guard: {area: p3, start: "3:00", duration: 90}}
  - {at: "1:00", id: msg2, deliver: {from: p4, to: p1}}
