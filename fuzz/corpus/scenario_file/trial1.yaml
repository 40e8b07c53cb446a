# The paper's trial 1 (Table 1): the planner inhibited. The robot wanders
# from p1 until a Guard at p6 is requested; Select Task then takes it to
# whichever task's next place is nearer, it completes the Guard and the
# delivery from p3 to p8.
name: aaai-trial-1
seed: 1
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: false}
requests:
  - {at: "3:20", id: guard1, guard: {area: p6, start: "8:00", duration: 200}}
  - {at: "4:12", id: msg1, deliver: {from: p3, to: p8}}
