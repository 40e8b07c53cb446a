# The places of the conference floor (maps/conference.draw.yaml), metres,
# map frame.
map: conference.yaml
waypoints:
  desk: [7.0, 10.2]      # in front of the registration desk
  hall: [16.0, 11.5]     # the middle of the hall
  room_a: [4.0, 16.5]
  room_b: [12.0, 15.0]
  room_c: {x: 20.0, y: 17.0, radius: 0.6}
  lounge: [28.0, 16.0]
  storage: [12.0, 4.0]
  press: [20.0, 4.5]
  exhibit: [28.0, 5.5]
dock: [2.0, 2.0, 1.5708]   # the charging station, in the dock room
