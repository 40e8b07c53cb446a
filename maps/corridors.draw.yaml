# The third floor: a floor of long corridors, 60 m by 34 m, an H-shaped
# building where the rooms hang off two corridors 60 m long, joined only by
# a short cross corridor in the middle, so a trip between two places often
# takes over a minute and a half at 0.4 m/s (the longest, from S1 to N1, is
# some 70 m). The office and the lab are small enough that every trip is
# short; this map is for the cases of the evaluation (docs/EVALUATION.md)
# where the drives are long and the order of the trips matters the most.
# `mba map draw maps/corridors.draw.yaml --out maps/corridors.yaml` turns
# this into corridors.yaml and corridors.pgm.
#
#   y=34 +-------------+--------------+--------------+--------------+
#        |     N1      |      N2      |      N3      |      N4      |
#        |     p7      |      p8      |      p9      |     p10      |
#   y=26 +-------  ----+-----  -------+-------  -----+---  ---------+
#        |  north corridor (60 m)                                   |
# y=23.5 +---------------------------+  +---------------------  ----+
#        |                           |  |                           |
#        |      CW  p5               |  |          CE  p6           |
#        |                           |  |                           |
# y=10.5 +----  ---------------------+  +---------------------------+
#        |  south corridor (60 m)                                   |
#    y=8 +----------  -+---------  ---+-------  -----+-----  -------+
#        | dock   S1   |      S2      |      S3      |      S4      |
#        |        p1   |      p2      |      p3      |      p4      |
#    y=0 +-------------+--------------+--------------+--------------+
#       x=0           15             30   28.75-31.25   45           60
#
# The corridors are 2.5 m wide (y = 8 to 10.5 and 23.5 to 26), the cross
# corridor runs between x = 28.75 and 31.25; gaps in the lines are doors
# (1.4 m). CW opens only onto the south corridor (at its west end), CE only
# onto the north one (at its east end). Every room has furniture of its
# own, and each corridor has something distinct every 10 m or so, a
# different thing on each (benches, a plant, a pillar, cabinets, a printer,
# a vending machine, a water cooler), so that the localizer can tell where
# along a 60 m corridor it is, and one corridor from the other.
image: corridors.pgm
size: [60, 34]
resolution: 0.05
wall_thickness: 0.15
walls:
  # outer walls
  - [0.1, 0.1, 59.9, 0.1]
  - [59.9, 0.1, 59.9, 33.9]
  - [59.9, 33.9, 0.1, 33.9]
  - [0.1, 33.9, 0.1, 0.1]
  # the south corridor
  - [0.1, 8, 59.9, 8]
  - [0.1, 10.5, 28.75, 10.5]
  - [31.25, 10.5, 59.9, 10.5]
  # the north corridor
  - [0.1, 26, 59.9, 26]
  - [0.1, 23.5, 28.75, 23.5]
  - [31.25, 23.5, 59.9, 23.5]
  # the cross corridor, between the two middle rooms
  - [28.75, 10.5, 28.75, 23.5]
  - [31.25, 10.5, 31.25, 23.5]
  # the walls between the south rooms and between the north rooms
  - [15, 0.1, 15, 8]
  - [30, 0.1, 30, 8]
  - [45, 0.1, 45, 8]
  - [15, 26, 15, 33.9]
  - [30, 26, 30, 33.9]
  - [45, 26, 45, 33.9]
boxes:
  # S1 (with the dock): a workbench along the west wall, a shelf
  - [0.3, 4.5, 1.0, 7.5]
  - [12.0, 0.3, 14.7, 0.9]
  # S2: two desks facing each other, a cabinet in the corner
  - [18.0, 3.0, 20.0, 4.0]
  - [18.0, 4.2, 20.0, 5.2]
  - [28.5, 0.3, 29.7, 1.5]
  # S3: a machine in the middle, a rack by the west wall
  - [35.5, 2.5, 38.5, 4.5]
  - [30.3, 5.5, 31.0, 7.7]
  # S4: a long bench along the south wall, a small table
  - [48.0, 0.3, 56.0, 0.9]
  - [57.0, 5.0, 58.5, 6.5]
  # CW: three lab benches, a cupboard by the east wall, and near p5 a
  # round table and a tall cabinet, so that the localizer has something
  # close by in the middle of this big room
  - [17.4, 21.6, 18.4, 22.6]
  - [23.4, 17.6, 24.0, 19.6]
  - [6.0, 14.0, 12.0, 15.0]
  - [6.0, 18.5, 12.0, 19.5]
  - [16.0, 14.0, 22.0, 15.0]
  - [27.9, 18.0, 28.6, 22.5]
  # CE: a big table, shelves along the south wall, a machine
  - [40.0, 15.0, 46.0, 18.0]
  - [33.0, 10.7, 38.0, 11.3]
  - [54.0, 12.0, 57.0, 14.5]
  # N1: a desk and a sofa
  - [1.0, 32.9, 4.0, 33.7]
  - [11.0, 29.5, 12.0, 32.5]
  # N2: a conference table
  - [18.0, 29.0, 24.0, 31.0]
  # N3: two desks along the north wall, a cabinet
  - [33.0, 32.9, 36.0, 33.7]
  - [40.0, 32.9, 43.0, 33.7]
  - [44.2, 27.0, 44.9, 29.0]
  # N4: a shelf along the east wall, two armchairs
  - [59.1, 27.0, 59.7, 32.0]
  - [50.0, 31.5, 51.0, 32.5]
  - [53.0, 31.5, 54.0, 32.5]
  # the south corridor, west to east: a cabinet at the dead end, a bench,
  # a plant, a pillar, a cabinet, a bench, a vending machine at the end
  - [0.3, 8.3, 0.9, 9.5]
  - [13.0, 10.0, 15.0, 10.4]
  - [24.7, 8.1, 25.3, 8.7]
  - [34.0, 9.9, 34.6, 10.5]
  - [43.0, 8.1, 44.5, 8.6]
  - [54.0, 10.0, 56.0, 10.4]
  - [58.9, 9.3, 59.8, 10.4]
  # the north corridor, west to east: a plant at the dead end, a bench, a
  # pillar, a printer, a sofa, a plant, a cabinet, a water cooler at the end
  - [0.3, 25.2, 0.9, 25.8]
  - [4.0, 23.6, 6.5, 24.0]
  - [16.0, 25.4, 16.6, 26.0]
  - [24.0, 23.6, 25.2, 24.2]
  - [35.0, 25.5, 37.5, 25.9]
  - [45.0, 23.6, 45.6, 24.2]
  - [51.5, 25.4, 53.0, 25.9]
  - [59.2, 23.6, 59.8, 24.6]
  # the cross corridor: a bench on its west side, a plant on its east side
  - [28.85, 15.0, 29.25, 17.0]
  - [30.6, 20.0, 31.15, 20.6]
openings:
  # S1 to S4, onto the south corridor (1.4 m)
  - [10.0, 7.7, 11.4, 8.3]
  - [22.0, 7.7, 23.4, 8.3]
  - [36.0, 7.7, 37.4, 8.3]
  - [50.0, 7.7, 51.4, 8.3]
  # N1 to N4, onto the north corridor
  - [8.0, 25.7, 9.4, 26.3]
  - [20.0, 25.7, 21.4, 26.3]
  - [38.0, 25.7, 39.4, 26.3]
  - [47.0, 25.7, 48.4, 26.3]
  # CW onto the south corridor, CE onto the north one
  - [4.0, 10.2, 5.4, 10.8]
  - [54.0, 23.2, 55.4, 23.8]
