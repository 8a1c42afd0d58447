#!/usr/bin/env python3
"""What rendering and frame output cost a run.

The rod scene at h = 0.2 mm with a frame every 100 steps (two fields rendered), against the
same run with --no-render, REPEATS times alternately; the fastest wall time of each (of the
process: the renders' drain at the end included), their ratio, the median of the ratios of the
pairs run one after the other, and the longest stall a frame
caused the solver (summary.json "output") against the mean time of a step.

    scripts/render_overhead.py [--csph build/csph] [--end 4e-6] [--repeats 3] [--h 2e-4]
                               [--baseline OTHER_CSPH]

--baseline times another build's --no-render run in the same rotation: a change to the frames'
path must not slow the run that renders nothing.

Two solver threads (OMP_NUM_THREADS, unless set). Measure on a quiet machine: a shared one
inflates both runs (two spinning OpenMP threads most of all), and the ratio with them.
"""
import argparse
import json
import os
import subprocess
import tempfile
import time

here = os.path.dirname(os.path.abspath(__file__))
ap = argparse.ArgumentParser()
ap.add_argument("--csph", default=os.path.join(here, "..", "build", "csph"))
ap.add_argument("--end", default="4e-6", help="time.end_s (1 ns steps)")
ap.add_argument("--repeats", type=int, default=3)
ap.add_argument("--h", default="2e-4", help="resolution.h")
ap.add_argument("--baseline", help="another csph whose --no-render run is timed alongside")
a = ap.parse_args()
os.environ.setdefault("OMP_NUM_THREADS", "2")
scene = os.path.join(here, "..", "configs", "rod_impact.json")
out = tempfile.mkdtemp(prefix="csph_render_overhead.")


def run(mode):
    args = [a.baseline if mode == "baseline_no_render" else a.csph, "run", scene, "--out", os.path.join(out, mode), "--overwrite", "--quiet",
            "--set", "resolution.h=" + a.h, "--set", "output.frame_interval_s=1e-7", "--set", "time.end_s=" + a.end]
    if mode != "render":
        args.append("--no-render")
    t0 = time.monotonic()
    subprocess.run(args, check=True)
    return time.monotonic() - t0


best = {"render": float("inf"), "no_render": float("inf")}
if a.baseline:
    best["baseline_no_render"] = float("inf")
pair_ratios = []
for k in range(a.repeats):
    w = {m: run(m) for m in best}
    pair_ratios.append(w["render"] / w["no_render"])
    print(f"  run {k + 1}: " + ", ".join(f"{m} {t:.2f} s" for m, t in w.items()), flush=True)
    best = {m: min(best[m], w[m]) for m in best}
s = json.load(open(os.path.join(out, "render", "summary.json")))
pngs = len(os.listdir(os.path.join(out, "render", "png")))
print(f"rod: {s['particles']} particles, {s['steps']} steps, {s['frames']} frames, {pngs} PNGs, "
      f"{s['threads']} threads")
print(f"fastest wall: render {best['render']:.2f} s, --no-render {best['no_render']:.2f} s, "
      f"ratio {best['render'] / best['no_render']:.3f}; median of the {len(pair_ratios)} runs' own ratios "
      f"{sorted(pair_ratios)[len(pair_ratios) // 2]:.3f} (steadier on a machine whose speed drifts)")
if a.baseline:
    print(f"baseline --no-render {best['baseline_no_render']:.2f} s: this build's --no-render / baseline's "
          f"{best['no_render'] / best['baseline_no_render']:.3f}")
o = s.get("output")  # absent before the frame writer
if o:
    print(f"longest frame stall {o['longest_frame_stall_s'] * 1e3:.3f} ms (step {o['longest_frame_stall_step']}), "
          f"mean {o['mean_frame_stall_s'] * 1e3:.3f} ms, CPU at most {o['longest_frame_stall_cpu_s'] * 1e3:.3f} ms"
          + (f", mean {o['mean_frame_stall_cpu_s'] * 1e3:.3f} ms" if "mean_frame_stall_cpu_s" in o else "")
          + f"; mean step {o['mean_step_s'] * 1e3:.3f} ms "
          f"(longest stall / step {o['longest_frame_stall_s'] / o['mean_step_s']:.2f})")
    if "longest_step_descheduled_s" in o:
        print(f"descheduled (wall less CPU time of the solver's thread): at most "
              f"{o['longest_frame_stall_descheduled_s'] * 1e3:.3f} ms in a frame's hand-over, "
              f"{o['longest_step_descheduled_s'] * 1e3:.3f} ms in a step's advance")
    if "steps_with_a_thread_yielded" in o:
        print(f"steps run on a thread fewer while the renderer drew: {o['steps_with_a_thread_yielded']} of {s['steps']}")
subprocess.run(["rm", "-rf", out])
