# The paper's trial 3 (Table 3): the planner inhibited, the robot guards p1
# and delivers from p1 to p2 and from p2 to p7; then the planner is switched
# on and a Guard at p6 is requested, and the robot proceeds to p6 and rests.
# (On the paper's robot, Survive was abbreviated Sur.)
name: aaai-trial-3
waypoints: ../../maps/office.waypoints.yaml
seed: 3
duration: "40:00"
end_when_idle: true
robot: {start: p4, max_speed: 0.5}
planner: {enabled: false}
motivations:
  Survive: {abbreviation: Sur}
requests:
  - {at: "8:02", id: guard1, guard: {area: p1, start: "9:20", duration: 90}}
  - {at: "10:54", id: msg1, deliver: {from: p1, to: p2}}
  - {at: "10:54", id: msg2, deliver: {from: p2, to: p7}}
  - {at: "21:35", planner: on}
  - {at: "21:35", id: guard2, guard: {area: p6, start: "24:47", duration: 60}}
