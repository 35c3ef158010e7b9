image: ros_small.png
resolution: 0.5
origin: [-2.0, -1.0, 0]
negate: false
occupied_thresh: 0.65
free_thresh: 0.196
