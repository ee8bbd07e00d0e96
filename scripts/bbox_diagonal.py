#!/usr/bin/env python3
"""bbox_diagonal.py MODEL -- the bounding-box diagonal of an STL (ASCII) or OFF surface
(the tool's default size is a twentieth of it)."""
import math
import re
import sys

p = sys.argv[1]
if p.endswith('.off'):
    t = open(p).read().split()
    i = 1 if t[0] == 'OFF' else 0
    n = int(t[i])
    pts = [tuple(map(float, t[i + 3 + 3 * k:i + 6 + 3 * k])) for k in range(n)]
else:
    pts = [tuple(map(float, m)) for m in
           re.findall(r'vertex\s+(\S+)\s+(\S+)\s+(\S+)', open(p, errors='ignore').read())]
lo = [min(q[k] for q in pts) for k in range(3)]
hi = [max(q[k] for q in pts) for k in range(3)]
print(math.dist(lo, hi))
