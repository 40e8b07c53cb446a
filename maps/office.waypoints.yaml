# The places of the trials on the office floor (metres, map frame).
map: office.yaml
waypoints:
  p1: [3.25, 4.5]      # office S1
  p2: [12.0, 15.5]     # office N2
  p3: [22.75, 4.5]     # office S4
  p4: [20.0, 10.0]     # the corridor
  p5: [4.0, 15.5]      # office N1
  p6: {x: 35.0, y: 13.0, radius: 0.6}   # the conference room, by its west door
  p7: [36.25, 4.5]     # office S6
  p8: [27.0, 15.5]     # office N4
dock: [9.75, 1.5, 1.5708]   # the charging station, in office S2
