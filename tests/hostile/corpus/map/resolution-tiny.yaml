# hostile: resolution tiny
# expect: resolution
# at line: 5
image: ../../../../maps/office.pgm
resolution: 1e-300
origin: [0, 0, 0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
mode: trinary
