model: cubic
files: log.csv
columns: {x: pos, f: {column: force, scale: kN}}
sg_window: 5
contact_threshold: 0.5N
max_iterations: 20
#%file log.csv
﻿t,pos,force
0,0,0
0.001,0.01,0.02
0.002,0.02,0.04
0.003,0.03,0.06
0.004,0.04,0.08
0.005,0.05,0.1
0.006,0.06,0.12
0.007,0.07,0.14
0.008,0.08,0.16
0.009,0.09,0.18
0.01,0.1,0.2
0.011,0.11,0.22