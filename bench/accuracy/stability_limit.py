#!/usr/bin/python3
"""Measured stability limit of velocity Verlet and Gear 6 on the two work-precision scenes
(issue 9 §2; the lattice values are in docs/performance.md §3): for each scheme, bisection on
dt_fraction (to 3 %) for the largest step at which the first STEPS steps of the scene run
without dem-solve's instability stop (exit 6). Verlet's instability beyond ω·Δt = 2 is
violent (the stop comes within tens of steps); Gear 6's is slow beyond its limit, so its
limit depends on the window (docs/performance.md).

    /usr/bin/python3 bench/accuracy/stability_limit.py [BUILD_DIR] [STEPS]

Writes bench/accuracy/stability_limit.csv.
"""
import argparse
import csv
import os
import subprocess

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
BUILD = os.path.join(ROOT, "build", "release")  # main() sets both from the command line
STEPS = 3000
SCENES = {"tension_40x40": os.path.join(HERE, "tension_40x40.yaml"),
          "compression_75x75": os.path.join(HERE, "compression_75x75.yaml")}
OUT = os.path.join(ROOT, "out", "accuracy", "limit")
# scheme, bracket of dt_fraction. Gear 6 (beyond its limit a slow growth, so a window-dependent
# limit: docs/performance.md §3) with WITH_GEAR6=1.
SCHEMES = [("verlet", 1.0, 3.0)] + ([("gear6", 1.0, 6.0)] if os.environ.get("WITH_GEAR6") == "1" else [])


def banner_dt(cfg, scheme, fraction):
    p = subprocess.run([os.path.join(BUILD, "bin", "dem-solve"), "--config", cfg, "--force", "--set",
                        "integrator.scheme=" + scheme, "--set", "time.dt_fraction=%g" % fraction, "--set",
                        "time.end=1e-12", "--set", "uniaxial.ramp_time=0", "--set", "output.run_dir=" + OUT + "/probe"],
                       capture_output=True, text=True)
    for line in p.stdout.splitlines():
        if "dt = " in line:
            return float(line.split("dt = ")[1].split(" s")[0])
    raise RuntimeError(p.stderr)


def stable(cfg, scheme, fraction):
    dt = banner_dt(cfg, scheme, fraction)
    end = STEPS * dt
    p = subprocess.run(["nice", "-n", "5", os.path.join(BUILD, "bin", "dem-solve"), "--config", cfg, "--force",
                        "--set", "integrator.scheme=" + scheme, "--set", "time.dt_fraction=%g" % fraction,
                        "--set", "time.end=%.6e" % end, "--set", "uniaxial.ramp_time=%.6e" % min(end, 1e-3),
                        "--set", "output.history_every=1000000", "--set", "output.run_dir=" + OUT + "/run"],
                       capture_output=True, text=True, env=dict(os.environ, OMP_NUM_THREADS="1"))
    if p.returncode not in (0, 6):
        raise RuntimeError(p.stderr)
    msg = p.stderr.strip().splitlines()[-1] if p.returncode == 6 else ""
    return p.returncode == 0, msg


def main():
    global BUILD, STEPS
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("build", nargs="?", default=BUILD, help="build folder holding bin/dem-solve (default build/release)")
    ap.add_argument("steps", nargs="?", type=int, default=STEPS, help="steps each trial runs (default 3000)")
    a = ap.parse_args()
    BUILD, STEPS = a.build, a.steps
    os.makedirs(OUT, exist_ok=True)
    rows = []
    for scene, cfg in SCENES.items():
        for scheme, lo, hi in SCHEMES:
            ok, _ = stable(cfg, scheme, lo)
            if not ok:
                rows.append({"scene": scene, "scheme": scheme, "limit_over_estimate": "< %g" % lo, "message": ""})
                continue
            msg_hi = ""
            ok, msg_hi = stable(cfg, scheme, hi)
            if ok:
                rows.append({"scene": scene, "scheme": scheme, "limit_over_estimate": "> %g" % hi, "message": ""})
                continue
            while hi / lo > 1.03:
                mid = (lo * hi) ** 0.5
                ok, msg = stable(cfg, scheme, mid)
                if ok:
                    lo = mid
                else:
                    hi, msg_hi = mid, msg
            rows.append({"scene": scene, "scheme": scheme, "limit_over_estimate": "%.3f" % lo,
                         "message": "at %.3f: %s" % (hi, msg_hi)})
            print(rows[-1], flush=True)
    with open(os.path.join(HERE, "stability_limit.csv"), "w") as f:
        f.write("# bench/accuracy/stability_limit.py: largest dt_fraction without an instability stop in the first "
                "%d steps (bisection to 3 %%)\n" % STEPS)
        w = csv.DictWriter(f, fieldnames=["scene", "scheme", "limit_over_estimate", "message"])
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
