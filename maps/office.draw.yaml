# The office floor of MBA's trials, in the spirit of the paper's Figure 2:
# 40 m by 20 m, an east-west corridor, offices north and south of it, a
# conference room at the east end. `mba map draw` turns this into
# office.yaml and office.pgm; a test checks that they match.
#
#   y=20 +--------+--------+--------+------+-------------+
#        |   N1   |   N2   |   N3   |  N4  | conference  |
#        |   p5   |   p2   |        |  p8  |     p6      |
# y=11.5 +--  ----+--  ----+--  ----+--  --+--  ------  -+
#        |  corridor                p4                   |
#  y=8.5 +--  ---+--  ---+--  ---+--  ---+--  ---+--  ---+
#        |  S1   |  S2   |  S3   |  S4   |  S5   |  S6   |
#        |  p1   | dock  |       |  p3   |       |  p7   |
#    y=0 +-------+-------+-------+-------+-------+-------+
image: office.pgm
size: [40, 20]
resolution: 0.05
wall_thickness: 0.15
walls:
  # outer walls
  - [0.1, 0.1, 39.9, 0.1]
  - [39.9, 0.1, 39.9, 19.9]
  - [39.9, 19.9, 0.1, 19.9]
  - [0.1, 19.9, 0.1, 0.1]
  # the corridor's walls
  - [0.1, 8.5, 39.9, 8.5]
  - [0.1, 11.5, 39.9, 11.5]
  # north rooms
  - [8, 11.5, 8, 19.9]
  - [16, 11.5, 16, 19.9]
  - [24, 11.5, 24, 19.9]
  - [30, 11.5, 30, 19.9]
  # south rooms
  - [6.5, 0.1, 6.5, 8.5]
  - [13, 0.1, 13, 8.5]
  - [19.5, 0.1, 19.5, 8.5]
  - [26, 0.1, 26, 8.5]
  - [32.5, 0.1, 32.5, 8.5]
boxes:
  # Furniture, different in every room, as in a real office: rooms that look
  # alike would leave a localizer nothing to tell them apart by.
  - [33, 14.5, 38, 17]         # conference table
  - [0.3, 18.6, 2.8, 19.8]     # N1: desk and a cupboard
  - [5.5, 12.5, 7.5, 13.3]
  - [8.3, 18.6, 10.8, 19.8]    # N2: desk
  - [20.0, 14.5, 22.5, 16.0]   # N3: a table in the middle
  - [24.3, 18.6, 26.8, 19.8]   # N4: desk and a cabinet
  - [29.2, 12.2, 29.7, 14.0]
  - [0.3, 0.3, 2.3, 1.3]       # S1: desk
  - [13.3, 0.3, 15.3, 1.3]     # S3: desks on two walls
  - [17.8, 2.0, 19.2, 4.5]
  - [19.8, 0.3, 21.8, 1.3]     # S4: desk and a cabinet
  - [25.2, 6.0, 25.7, 7.8]
  - [30.0, 3.0, 32.0, 4.0]     # S5: a sofa
  - [35.0, 0.3, 39.5, 0.8]     # S6: a shelf and a round table
  - [37.5, 5.5, 38.5, 6.5]
  - [21, 10.9, 23, 11.3]       # a bench along the corridor's north wall
openings:
  # north doors (1 m), conference doors (1.5 m)
  - [3.5, 11.2, 4.5, 11.8]
  - [11.5, 11.2, 12.5, 11.8]
  - [19.5, 11.2, 20.5, 11.8]
  - [26.5, 11.2, 27.5, 11.8]
  - [31.5, 11.2, 33, 11.8]
  - [37, 11.2, 38.5, 11.8]
  # south doors (1 m)
  - [2.75, 8.2, 3.75, 8.8]
  - [9.25, 8.2, 10.25, 8.8]
  - [15.75, 8.2, 16.75, 8.8]
  - [22.25, 8.2, 23.25, 8.8]
  - [28.75, 8.2, 29.75, 8.8]
  - [35.75, 8.2, 36.75, 8.8]
