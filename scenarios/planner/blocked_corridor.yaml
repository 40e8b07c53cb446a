# The planner meets people who will not move. The robot, in the corridor
# at p4, is to guard p7 from 1:50 and to deliver a message from p5 to p2.
# The plan goes east for the Guard first, but a person stands in the
# corridor from the start until 6:00: Goto cannot get past, the action runs
# far longer than planned and times out. Planning again from there, the
# Guard can no longer begin on time: it is cancelled, and the plan turns the
# robot west for the delivery. (A tight timeout, 20 % and 5 s over the
# planned time, so that the timeout comes before the projection of the plan
# would show the Guard late.)
name: blocked-corridor
waypoints: ../../maps/office.waypoints.yaml
seed: 7
duration: "20:00"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
planner: {enabled: true, timeout_margin: 0.2, timeout_slack: 5}
requests:
  - {at: "0:05", id: guard1, guard: {area: p7, start: "1:50", duration: 60}}
  - {at: "0:05", id: msg1, deliver: {from: p5, to: p2}}
people:
  - {route: [{at: [28.0, 8.9], wait: 360}, [28.0, 9.0]], speed: 0.5, start: "0:00"}
  - {route: [{at: [28.0, 9.6], wait: 360}, [28.0, 9.7]], speed: 0.5, start: "0:00"}
  - {route: [{at: [28.0, 10.3], wait: 360}, [28.0, 10.4]], speed: 0.5, start: "0:00"}
  - {route: [{at: [28.0, 11.0], wait: 360}, [28.0, 11.1]], speed: 0.5, start: "0:00"}
