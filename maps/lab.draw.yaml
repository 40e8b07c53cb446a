# The second floor: a laboratory wing, 36 m by 28 m, whose corridor is a
# ring around two central labs, with rooms on all four sides. Unlike the
# office's one corridor, most places can be reached two ways round, which
# is what the evaluation (docs/EVALUATION.md) wants of a second map.
# `mba map draw maps/lab.draw.yaml --out maps/lab.yaml` turns this into
# lab.yaml and lab.pgm.
#
#   y=28 +------+------------+------------+------+
#        |      |     N1     |     N2     |      |
#        |  W2  |     p7     |     p8     |  E2  |
#   y=21 |  p2  +-------  ---+--  --------+  p6  |
#        |                                       |
#        |      |  +---------+---------+         |
#   y=14 +----- |  |   C1    |   C2    |  |      |
#        |         |   p9    |   p10      |------+ y=13
#        |      |  +---  ----+---------+         |
#        |  W1                                E1 |
#    y=7 |  p1  +------  ----+------  ----+  p5  |
#        | dock |    S1 p3   |    S2 p4   |      |
#    y=0 +------+------------+------------+------+
#       x=0     7  9.5       18        26.5 29   36
#
# The ring corridor runs between x = 7 and 9.5 (west), 26.5 and 29 (east),
# y = 7 and 9.5 (south), 18.5 and 21 (north); gaps in the lines are doors.
# Every room has furniture of its own, and the ring's four legs each have
# something the others do not (a bench, a printer, a plant, a cabinet), so
# that the localizer can tell one leg, and one room, from another.
image: lab.pgm
size: [36, 28]
resolution: 0.05
wall_thickness: 0.15
walls:
  # outer walls
  - [0.1, 0.1, 35.9, 0.1]
  - [35.9, 0.1, 35.9, 27.9]
  - [35.9, 27.9, 0.1, 27.9]
  - [0.1, 27.9, 0.1, 0.1]
  # the ring's outer side: the walls of the rooms round it
  - [7, 0.1, 7, 27.9]
  - [29, 0.1, 29, 27.9]
  - [7, 7, 29, 7]
  - [7, 21, 29, 21]
  # the ring's inner side: the central labs
  - [9.5, 9.5, 26.5, 9.5]
  - [26.5, 9.5, 26.5, 18.5]
  - [26.5, 18.5, 9.5, 18.5]
  - [9.5, 18.5, 9.5, 9.5]
  - [18, 9.5, 18, 18.5]
  # the walls between rooms
  - [0.1, 14, 7, 14]
  - [29, 13, 35.9, 13]
  - [18, 0.1, 18, 7]
  - [18, 21, 18, 27.9]
boxes:
  # W1 (with the dock): a workbench along the north wall, a shelf
  - [0.3, 12.6, 4.5, 13.8]
  - [0.3, 7.5, 0.9, 10.5]
  # W2: a round meeting table and a whiteboard stand
  - [2.5, 18.5, 4.5, 20.5]
  - [5.8, 24.5, 6.7, 26.5]
  # S1: two desks facing each other
  - [9.0, 2.0, 11.0, 3.0]
  - [9.0, 3.2, 11.0, 4.2]
  - [15.5, 0.3, 17.7, 0.9]
  # S2: an instrument rack in the corner, a long bench
  - [27.4, 0.3, 28.7, 1.8]
  - [19.0, 5.8, 24.0, 6.6]
  # E1: a machine in the middle
  - [31.5, 3.5, 33.5, 6.0]
  # E2: cupboards along the east wall and a sofa
  - [35.0, 15.0, 35.7, 20.0]
  - [30.0, 25.5, 32.5, 27.5]
  # N1: a cabinet and a small table
  - [7.4, 26.8, 9.4, 27.6]
  - [13.0, 23.0, 14.0, 24.0]
  # N2: a long desk along the north wall
  - [20.0, 27.0, 27.0, 27.6]
  - [26.5, 22.0, 28.6, 23.0]
  # C1: a lab bench in the middle
  - [11.5, 11.5, 16.0, 12.5]
  # C2: two benches along the walls
  - [19.0, 17.4, 22.0, 18.2]
  - [25.5, 10.0, 26.2, 12.5]
  # the ring: a bench in the south leg, a printer in the east leg, a plant
  # in the north-west corner, a cabinet in the west leg
  - [21.0, 9.0, 23.5, 9.4]
  - [28.2, 15.5, 28.8, 16.5]
  - [7.3, 20.0, 8.1, 20.8]
  - [7.1, 12.5, 7.6, 13.5]
openings:
  # W1, W2 (1.2 m)
  - [6.7, 10.0, 7.3, 11.2]
  - [6.7, 16.6, 7.3, 17.8]
  # E1, E2
  - [28.7, 9.8, 29.3, 11.0]
  - [28.7, 18.8, 29.3, 20.0]
  # S1, S2
  - [12.2, 6.7, 13.4, 7.3]
  - [24.6, 6.7, 25.8, 7.3]
  # N1, N2
  - [15.0, 20.7, 16.2, 21.3]
  - [20.2, 20.7, 21.4, 21.3]
  # C1 from the south leg, C2 from the east leg
  - [13.4, 9.2, 14.6, 9.8]
  - [26.2, 14.6, 26.8, 15.8]
