# The AAAI Challenge day on the paper's office floor, with the planner on
# (--planner off for Select Task and Survive alone): registering at the
# corridor desk, a talk in the conference room, a Guard and three messages,
# on half of a small battery. The planner plans the charging at the dock
# in office S2 and keeps the battery above the reserve.
name: challenge-office-day
application: ../../applications/challenge.yaml
waypoints: ../../maps/office.waypoints.yaml
seed: 12
duration: "40:00"
end_when_idle: true
robot: {start: p1, battery: 0.5, battery_wh: 2, standing_w: 0.3, driving_w: 24, charging_w: 40}
planner: {enabled: true}
requests:
  - {at: "0:05", id: register, type: Register, params: {desk: p4, opens: "1:00", closes: "30:00"}}
  - {at: "0:05", id: talk, type: Give-Talk, params: {room: p6, start: "12:00", duration: 180}}
  - {at: "0:10", id: msg1, deliver: {from: p2, to: p7}}
  - {at: "2:00", id: msg2, deliver: {from: p3, to: p5}}
  - {at: "4:00", id: guard1, guard: {area: p8, start: "19:00", duration: 120}}
  - {at: "9:00", id: msg3, deliver: {from: p7, to: p1}}
