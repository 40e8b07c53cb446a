# hostile: negate two
# expect: negate
# at line: 7
image: ../../../../maps/office.pgm
resolution: 0.05
origin: [0, 0, 0]
negate: 2
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
