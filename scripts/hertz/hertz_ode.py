"""Hertz impact of two identical elastic spheres by integrating m* d''= -k d^1.5 (k = 4/3 E* sqrt(R*)):
contact time, peak force, and the span where F > 1 % of its peak (to compare with a thresholded
SPH force history). usage: hertz_ode.py [R E nu rho v_rel]"""
import math, sys
R, E, nu, rho, v = (float(a) for a in sys.argv[1:6]) if len(sys.argv) > 5 else (5e-3, 200e9, 0.3, 7850, 10.0)
m = 4 / 3 * math.pi * R**3 * rho
ms, Rs, Es = m / 2, R / 2, E / (2 * (1 - nu * nu))
k = 4 / 3 * Es * math.sqrt(Rs)
tc_formula = 2.868 * (ms**2 / (Rs * Es**2 * v)) ** 0.2
dmax = (15 * ms * v * v / (16 * Es * math.sqrt(Rs))) ** 0.4
fmax = k * dmax**1.5
dt = tc_formula / 2e5
d, u, t, F = 0.0, v, 0.0, []
while True:
    a = -k * max(d, 0) ** 1.5 / ms
    u += a * dt; d += u * dt; t += dt
    if d <= 0: break
    F.append((t, k * d**1.5))
tc = t
on = [tt for tt, f in F if f > 0.01 * fmax]
print(f"m = {m:.6e} kg, E* = {Es:.5e} Pa, R* = {Rs} m, m* = {ms:.6e} kg, v = {v} m/s")
print(f"t_c formula {tc_formula*1e6:.4f} us, ODE {tc*1e6:.4f} us; F_max {fmax:.1f} N (ODE {max(f for _, f in F):.1f}); "
      f"delta_max {dmax*1e6:.3f} um; a_max {math.sqrt(Rs*dmax)*1e3:.4f} mm; t(F > 1% F_max) {(on[-1]-on[0])*1e6:.4f} us")
