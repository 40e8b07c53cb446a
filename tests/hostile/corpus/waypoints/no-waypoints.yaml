# hostile: no waypoints
# expect: waypoints
# at line: -
map: ../../../../maps/office.yaml
dock: [9.75, 1.5, 1.5708]
