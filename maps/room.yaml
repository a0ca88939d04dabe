# A hand-drawn room: 40 x 30 pixels of 0.1 m, walls black, an unknown (grey) patch.
image: room.pgm
resolution: 0.1
origin: [-2.0, -1.5, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
