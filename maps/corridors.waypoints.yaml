# The places of the third floor, the floor of long corridors
# (maps/corridors.draw.yaml), metres, map frame.
map: corridors.yaml
waypoints:
  p1: [6.0, 4.0]       # S1, the south-west room with the dock
  p2: [24.0, 4.0]      # S2, the desks
  p3: [41.0, 4.5]      # S3, the machine room
  p4: [52.0, 4.0]      # S4, the long bench
  p5: [20.0, 20.0]     # CW, the west middle lab, entered from the south corridor
  p6: [50.0, 18.0]     # CE, the east middle lab, entered from the north corridor
  p7: [6.0, 30.0]      # N1, the north-west office
  p8: [27.5, 30.0]     # N2, the conference room
  p9: [38.0, 30.0]     # N3, the two desks
  p10: [52.0, 29.0]    # N4, the lounge at the north-east corner
dock: [3.0, 1.5, 1.5708]   # the charging station, in S1
