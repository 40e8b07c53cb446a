# hostile: x huge
# expect: p1
# at line: 6
map: ../../../../maps/office.yaml
waypoints:
  p1: [1e308, 4.5]
  p2: [12.0, 15.5]
  p6: {x: 35.0, y: 13.0, radius: 0.6}
dock: [9.75, 1.5, 1.5708]
