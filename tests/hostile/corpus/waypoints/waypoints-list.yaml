# hostile: waypoints list
# expect: waypoints
# at line: 5
map: ../../../../maps/office.yaml
waypoints: [p1, p2]
dock: [9.75, 1.5, 1.5708]
