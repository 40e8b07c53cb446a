# The AAAI Challenge day on the conference floor, with the planner on.
# The robot starts in the hall with 60 % of a small battery: registering,
# a talk in room C, a Guard at the press office and four messages take more
# energy than that and a full charge together. The planner plans the
# charging at the dock inside the day, where it costs the least, and never
# lets the battery below the reserve (30 %): Survive's low-battery Recharge
# (25 %) never comes. With --planner off, Select Task goes to the nearest
# task first and Survive sends the robot to the dock when the battery runs
# low; the tasks still get done.
name: challenge-day
application: ../../applications/challenge.yaml
seed: 11
duration: "40:00"
end_when_idle: true
robot: {start: hall, battery: 0.6, battery_wh: 2, standing_w: 0.3, driving_w: 24, charging_w: 40}
planner: {enabled: true}
requests:
  - {at: "0:05", id: register, type: Register, params: {desk: desk, opens: "2:00", closes: "28:00"}}
  - {at: "0:05", id: talk, type: Give-Talk, params: {room: room_c, start: "11:00", duration: 180}}
  - {at: "0:10", id: msg1, deliver: {from: storage, to: lounge}}
  - {at: "0:10", id: msg2, deliver: {from: exhibit, to: room_a}}
  - {at: "3:00", id: guard1, guard: {area: press, start: "17:00", duration: 120}}
  - {at: "5:00", id: msg3, deliver: {from: room_b, to: exhibit}}
  - {at: "12:00", id: msg4, deliver: {from: lounge, to: storage}}
people:
  - {route: [[1.5, 10.0], [30.5, 10.0]], speed: 0.7, start: "0:00", loop: true}
  - {route: [{at: [16.0, 8.0], wait: 90}, [16.0, 12.0], [6.0, 12.0]], speed: 0.5, start: "1:00"}
