# hostile: occupied thresh above one
# expect: occupied_thresh
# at line: 8
image: ../../../../maps/office.pgm
resolution: 0.05
origin: [0, 0, 0]
negate: 0
occupied_thresh: 1.5
free_thresh: 0.196
mode: trinary
