# A conference floor for the AAAI Challenge day (applications/challenge.yaml):
# 32 m by 20 m, a wide hall across the middle with the registration desk in
# it, three talk rooms and a lounge to the north, the dock room, a storage
# room, the press office and the exhibit room to the south.
# `mba map draw maps/conference.draw.yaml --out maps/conference.yaml` turns
# this into conference.yaml and conference.pgm.
#
#   y=20 +--------+--------+--------+--------+
#        | room A | room B | room C | lounge |
#        |   pa   |   pb   |   pc   | lounge |
#   y=13 +---  ---+---  ---+---  ---+---  ---+
#        |    desk                      hall |
#        |    [==] (posters)    (posters)    |
#    y=7 +---  ---+---  ---+---  ---+---  ---+
#        |  dock  | storage|  press | exhibit|
#    y=0 +--------+--------+--------+--------+
#       x=0       8        16       24       32
#
# Gaps in the lines are doors (1.2 m). The hall has poster boards and the
# desk, and every room its own furniture, so that the localizer can tell one
# from another.
image: conference.pgm
size: [32, 20]
resolution: 0.05
wall_thickness: 0.15
walls:
  # outer walls
  - [0.1, 0.1, 31.9, 0.1]
  - [31.9, 0.1, 31.9, 19.9]
  - [31.9, 19.9, 0.1, 19.9]
  - [0.1, 19.9, 0.1, 0.1]
  # the hall's sides
  - [0.1, 7, 31.9, 7]
  - [0.1, 13, 31.9, 13]
  # between the rooms
  - [8, 0.1, 8, 7]
  - [16, 0.1, 16, 7]
  - [24, 0.1, 24, 7]
  - [8, 13, 8, 19.9]
  - [16, 13, 16, 19.9]
  - [24, 13, 24, 19.9]
boxes:
  # the hall: the registration desk, two poster boards
  - [6.0, 8.6, 8.0, 9.2]
  - [11.0, 9.8, 13.0, 10.2]
  - [19.0, 9.8, 21.0, 10.2]
  # room A: a lectern and rows of seats
  - [1.0, 18.6, 2.0, 19.4]
  - [5.5, 14.5, 7.6, 15.0]
  # room B: a long table
  - [9.5, 16.5, 14.5, 17.5]
  # room C: a lectern, one row of seats
  - [22.0, 18.6, 23.0, 19.4]
  - [21.2, 15.0, 23.6, 15.5]
  # the lounge: sofas
  - [30.5, 14.0, 31.6, 18.0]
  - [25.0, 18.8, 28.0, 19.6]
  # the dock room: a shelf (the dock is in the south-west corner)
  - [5.5, 0.4, 7.6, 1.2]
  # storage: crates
  - [9.0, 0.5, 11.0, 2.5]
  - [13.5, 4.0, 15.5, 6.0]
  # the press office: desks
  - [17.0, 2.0, 19.0, 3.0]
  - [21.0, 2.0, 23.0, 3.0]
  # the exhibit room: a stand in the middle
  - [27.0, 2.5, 29.0, 4.5]
openings:
  # to the south rooms
  - [3.4, 6.7, 4.6, 7.3]
  - [11.4, 6.7, 12.6, 7.3]
  - [19.4, 6.7, 20.6, 7.3]
  - [27.4, 6.7, 28.6, 7.3]
  # to the north rooms
  - [3.4, 12.7, 4.6, 13.3]
  - [11.4, 12.7, 12.6, 13.3]
  - [19.4, 12.7, 20.6, 13.3]
  - [27.4, 12.7, 28.6, 13.3]
