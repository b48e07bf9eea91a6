image: "image.pgm"
resolution: 0.1
origin:
  - -1.5
  - 2
  - 0.3
mode: scale
negate: true
occupied_thresh: 0.6
free_thresh: 0.2
