# hostile: unknown key
# expect: unknown key 'z'
# at line: 8
map: ../../../../maps/office.yaml
waypoints:
  p1: [3.25, 4.5]
  p2: [12.0, 15.5]
  p6: {x: 35.0, y: 13.0, radius: 0.6, z: 3}
dock: [9.75, 1.5, 1.5708]
