# The paper's trial 2 (Table 2), with the planner on: a Guard at p6, then a
# delivery from p3 to p8 that cannot be made before the Guard begins. Until
# the reactive planner lands, Plan makes no recommendation and Select Task
# leads; the run shows where the planner's influence will go.
name: aaai-trial-2
waypoints: ../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "9:35", duration: 360}}
  - {at: "1:39", id: msg1, deliver: {from: p3, to: p8}}
