"""Contact patch of a csph frame: the particles with a contact force, their penetration and force.
usage: patch.py FRAME.vtp"""
import math, sys
sys.path.insert(0, __import__("os").path.dirname(__file__))
import vtp
t, d = vtp.read(sys.argv[1])
x, b, f, p = d["Points"], d["body"], d["contact_force"], d["penetration"]
print(f"t = {t*1e6:.2f} us")
tot = [0.0, 0.0]
for i in range(len(b)):
    if f[i][1] != 0.0 or f[i][0] != 0.0:
        tot[b[i]] += f[i][1]
        print(f"body {b[i]} r={x[i][0]*1e3:7.4f} z={x[i][1]*1e3:8.4f} mm spacing={d['spacing'][i]*1e3:.4f} "
              f"F=({f[i][0]:8.1f},{f[i][1]:8.1f}) N p={p[i]*1e6:6.2f} um szz={d['stress'][i][1]/1e9:7.3f} GPa")
print("sum Fz per body", tot)
for bb in (0, 1):
    m = sum(d["mass"][i] for i in range(len(b)) if b[i] == bb)
    print(f"mass body {bb}: {m:.6e} kg (nominal {4/3*math.pi*(5e-3)**3*7850:.6e})")
