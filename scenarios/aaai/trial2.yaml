# The paper's trial 2 (Table 2), with the planner on. A Guard at p6 is
# requested; the robot goes there early. Then a delivery from p3 to p8 is
# requested: there is time to get the message at p3 before the Guard, not
# to deliver it at p8 as well. The planner takes the robot to p3, back to p6
# for the Guard on time, then to p8. (Times are those of this office and a
# 0.5 m/s robot; the paper's building was larger.) With --planner off, the
# robot waits at p6 through the Guard and only then goes to p3 and p8.
name: aaai-trial-2
waypoints: ../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - {at: "2:30", id: msg1, deliver: {from: p3, to: p8}}
