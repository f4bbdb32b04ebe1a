model: hammerstein
files: [a.csv, b.csv]
columns: {t: {column: time, scale: ms}, u: imp.u, y: {column: imp.dx, scale: 0.001}}
resample: 1ms
length_unit: mm
normalise: mass
fix: {alpha4: 0}
init: {K: 2N/mm, M: 1}
loss: huber
loss_scale: 0.5
min_fit: 40
segment: 8
continuity: 10
out: out
block: imp
lever: 100mm
axis: y
plots: false
progress: false
#%file a.csv
time,imp.u,imp.dx
0,1,2
1,0.98,1.98
2,0.921,1.92
3,0.825,1.83
4,0.697,1.7
5,0.54,1.54
6,0.362,1.36
7,0.17,1.17
8,-0.0292,0.971
9,-0.227,0.773
10,-0.416,0.584
11,-0.589,0.411
#%file b.csv
time,imp.u,imp.dx
0,0,-1
1.5,0.0998,-0.9
3,0.199,-0.801
4.5,0.296,-0.704
6,0.389,-0.611
7.5,0.479,-0.521
9,0.565,-0.435
10.5,0.644,-0.356
12,0.717,-0.283
13.5,0.783,-0.217
15,0.841,-0.159
16.5,0.891,-0.109
