# hostile: yaml alias bomb
# expect: aliases expanded
# at line: -
name: hostile
waypoints: ../../../../maps/office.waypoints.yaml
seed: 2
duration: "30:00"
end_when_idle: true
robot: {start: p1, max_speed: 0.5}
planner: {enabled: true}
requests:
  - {at: "0:26", id: guard1, guard: {area: p6, start: "4:19", duration: 360}}
  - {at: "2:30", id: msg1, deliver: {from: p3, to: p8}}
l0: &l0 [x, x, x, x, x, x, x, x, x]
l1: &l1 [*l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0, *l0]
l2: &l2 [*l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1, *l1]
l3: &l3 [*l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2, *l2]
l4: &l4 [*l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3, *l3]
l5: &l5 [*l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4, *l4]
l6: &l6 [*l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5, *l5]
l7: &l7 [*l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6, *l6]
l8: &l8 [*l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7, *l7]
l9: &l9 [*l8, *l8, *l8, *l8, *l8, *l8, *l8, *l8, *l8]
