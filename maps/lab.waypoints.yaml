# The places of the second floor (maps/lab.draw.yaml), metres, map frame.
map: lab.yaml
waypoints:
  p1: [4.0, 9.0]       # W1, the west room with the dock
  p2: [3.0, 23.5]      # W2, the meeting room
  p3: [13.0, 3.5]      # S1, the desks
  p4: [23.0, 3.5]      # S2, the instrument room
  p5: [32.5, 9.0]      # E1, the machine room
  p6: [32.0, 19.5]     # E2, the lounge
  p7: [11.0, 24.5]     # N1
  p8: [24.0, 24.5]     # N2, the long desk
  p9: {x: 13.5, y: 15.0, radius: 0.6}   # C1, the central west lab
  p10: [22.0, 13.5]    # C2, the central east lab
dock: [3.5, 1.5, 1.5708]   # the charging station, in W1
