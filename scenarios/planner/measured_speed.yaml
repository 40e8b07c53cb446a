# Plans made at the speed the robot makes (from the decision suite, seed
# 700228, comes-back, the floor of long corridors). The robot drives its
# corridors at about 0.5 m/s; plans made at the configured 0.4 m/s found no
# time to get msg1 at p1 on the way from guard2 (p5) to guard3 (p8), drove
# straight to p8 and waited there 66 s, and got msg1 after the Guard: done
# 10 % later than without the planner. With measure_speed, once 20 m of its
# moves are measured, Plan plans at 90 % of the measured speed (at most 90 %
# of the top speed): msg1 is got on the way, as without the planner, and
# guard3 is still kept on time.
name: measured-speed
waypoints: ../../maps/corridors.waypoints.yaml
seed: 700228
duration: "33:32"
end_when_idle: true
robot: {start: p7, max_speed: 0.5}
planner: {enabled: true, measure_speed: true}
requests:
  - {at: "02:29", id: guard1, guard: {area: p4, start: "09:14", duration: 356}}
  - {at: "02:41", id: guard2, guard: {area: p5, start: "09:32", duration: 89}}
  - {at: "03:22", id: msg2, deliver: {from: p6, to: p9}}
  - {at: "07:07", id: msg3, deliver: {from: p7, to: p4}}
  - {at: "09:41", id: msg1, deliver: {from: p1, to: p9}}
  - {at: "09:52", id: guard3, guard: {area: p8, start: "14:42", duration: 79}}
