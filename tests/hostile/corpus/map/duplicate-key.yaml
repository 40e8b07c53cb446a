# hostile: duplicate key
# expect: key 'negate' is given twice
# at line: 8
image: ../../../../maps/office.pgm
resolution: 0.05
origin: [0, 0, 0]
negate: 0
negate: 1
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
