map: office.yaml
waypoints:
  a: [3, 4.5]
  b: {x: 12000000000, y: 15.5, radius: 0.5}
dock: [9.75, 1.5, 0]
