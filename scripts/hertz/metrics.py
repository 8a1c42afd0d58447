"""Hertz metrics of csph sphere-sphere runs: contact time (summary first/last pair, and the span
where contact_force_N exceeds 1 % of its peak), peak force (max of the history column), restitution
(relative rebound over relative approach velocity, body means in the last row), the share of the
initial kinetic energy the penalty springs hold at the peak (contact_stored_J / KE0) and the
energy the rate term took.  usage: metrics.py REF_TC REF_F REF_TC1 RUN_DIR...
(REF_TC1: Hertz's span with F > 1 % of its peak, scripts/hertz/hertz_ode.py)"""
import csv, json, sys

tc_ref, f_ref, tc1_ref = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
print(f"{'run':28s} {'h_mm':>6s} {'N':>6s} {'t_c us':>8s} {'err':>7s} {'t_c(1%F)':>8s} {'err':>7s} "
      f"{'F_max N':>8s} {'err':>7s} {'e':>6s} {'pairs@pk':>8s} {'stored/KE0':>10s} {'damped/KE0':>10s} {'wall s':>7s}")
for d in sys.argv[4:]:
    rows = list(csv.DictReader(open(d + "/history.csv")))
    s = json.load(open(d + "/summary.json"))
    sc = json.load(open(d + "/scene.json"))
    h = sc["resolution"]["h"]
    t = [float(r["time_s"]) for r in rows]
    F = [float(r["contact_force_N"]) for r in rows]
    fmax = max(F)
    imax = F.index(fmax)
    on = [i for i, f in enumerate(F) if f > 0.01 * fmax]
    tc1 = t[on[-1]] - t[on[0]] if on and on[-1] < len(t) - 1 else float("nan")
    c = s.get("contact", {})
    ended = c.get("last_time_s", 0) >= t[-1] * (1 - 1e-9)
    tc = float("nan") if ended else c["last_time_s"] - c["first_time_s"]
    b0, b1 = sc["bodies"][0]["name"], sc["bodies"][1]["name"]
    v0 = sc["bodies"][1]["velocity"][1] - sc["bodies"][0]["velocity"][1]
    vf = float(rows[-1][b1 + ".mean_vz_mps"]) - float(rows[-1][b0 + ".mean_vz_mps"])
    ke0 = float(rows[0]["kinetic_J"])
    st = float(rows[imax]["contact_stored_J"]) / ke0
    dm = float(rows[-1]["contact_damped_J"]) / ke0
    print(f"{d[-28:]:28s} {h*1e3:6.3f} {s['particles']:6d} {tc*1e6:8.3f} {100*(tc/tc_ref-1):+6.1f}% {tc1*1e6:8.3f} "
          f"{100*(tc1/tc1_ref-1):+6.1f}% {fmax:8.1f} {100*(fmax/f_ref-1):+6.1f}% {-vf/v0:6.3f} {rows[imax]['contact_pairs']:>8s} {st:10.3f} {dm:10.4f} "
          f"{s['wall_seconds']:7.1f}")
