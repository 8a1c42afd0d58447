"""Effective modulus of the penalty gap in a csph frame: for each contact particle of body 1,
traction = F_z / (2 pi r d) (its face), strain = p / d, modulus = traction / strain, against E and
the confined modulus M = rho0 c0^2 + 4G/3.  usage: layer_modulus.py FRAME.vtp E M"""
import math, os, sys
sys.path.insert(0, os.path.dirname(__file__))
import vtp
t, d = vtp.read(sys.argv[1])
E, M = float(sys.argv[2]), float(sys.argv[3])
x, b, f, p, sp = d["Points"], d["body"], d["contact_force"], d["penetration"], d["spacing"]
print(f"t = {t*1e6:.2f} us")
rows = sorted((x[i][0], i) for i in range(len(b)) if b[i] == 1 and f[i][1] != 0.0)
for r, i in rows:
    tr = f[i][1] / (2 * math.pi * r * sp[i])
    eps = p[i] / sp[i]
    mod = tr / eps if eps > 0 else float("nan")
    print(f"r = {r*1e3:6.3f} mm  traction {tr/1e9:6.2f} GPa  p/d = {eps:6.3f}  modulus {mod/1e9:7.1f} GPa = {mod/E:5.3f} E = {mod/M:5.3f} M  "
          f"particle szz {d['stress'][i][1]/1e9:6.2f} GPa")
