#!/usr/bin/python3
"""Post-peak study of issue 9 §2(b): does the integrator or the time step contribute to the
complete disintegration after the peak in compression that the paper reports? Reads the
compression runs of bench/accuracy/work_precision.py (same scene, same seed; Gear 6 at 1.0 and
2.0 Δt_crit and the paper's 5e-7 s, velocity Verlet at 0.5 to 1.5 Δt_crit) and writes
  bench/accuracy/postpeak.csv  per run, at fixed multiples of the reference's peak strain:
                               σ/σ_peak,ref, kinetic energy / prescribed work, broken bonds
  bench/accuracy/postpeak.png  σ(ε), kinetic energy and broken-bond count against ε
    /usr/bin/python3 bench/accuracy/postpeak.py
"""
import argparse
import csv
import os
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import work_precision as wp  # noqa: E402  (work_precision.py puts the dem2d package on the path)
from dem2d.curves import interpolate_clamped  # noqa: E402
from dem2d.figures import pyplot  # noqa: E402
from dem2d.measures import parabolic_peak  # noqa: E402

RUNS = ["reference gear6 dt=1.0", "gear6 dt=2.0", "paper gear6 dt=5e-7 s", "verlet dt=1.0",
        "verlet dt=1.25", "verlet dt=1.5", "verlet dt=1.25 n_ip=4", "default verlet dt=1.4", "default half rate", "default double rate"]
MULTIPLES = [1.0, 1.1, 1.25, 1.5, 1.65]


def at(h, key, x):
    return interpolate_clamped(h["strain"], h[key], x)


def main():
    argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter).parse_args()
    hist = {}
    for name in RUNS:
        h = wp.read_run_history(wp.run_dir_of("compression", name))
        if h is not None:
            h["ke_over_work"] = [k / max(w, 1e-30) for k, w in zip(h["kinetic"], h["prescribed_work"])]
            hist[name] = h
    ref = hist.get(RUNS[0])
    if ref is None:
        sys.exit("no reference run: run work_precision.py compression first")
    rpeak, rx = parabolic_peak(ref["strain"], ref["stress"])
    rows = []
    for name, h in hist.items():
        for m in MULTIPLES:
            x = m * rx
            if x > h["strain"][-1]:
                continue
            rows.append({"run": name, "strain_over_peak_strain": m, "stress_over_ref_peak": at(h, "stress", x) / rpeak,
                         "kinetic_over_work": at(h, "ke_over_work", x), "bonds_broken": int(at(h, "bonds_broken", x)),
                         "contacts": int(at(h, "contacts", x))})
    with open(os.path.join(HERE, "postpeak.csv"), "w") as f:
        f.write("# bench/accuracy/postpeak.py: compression 75x75 (bench/accuracy/compression_75x75.yaml); reference peak "
                "%.5g Pa at strain %.5g\n" % (rpeak, rx))
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    plt = pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for name, h in hist.items():
        ls = "-" if "gear6" in name else "--" if "verlet" in name else ":"
        eps = [e / rx for e in h["strain"]]
        ax[0].plot(eps, [s / rpeak for s in h["stress"]], ls, lw=1, label=name)
        ax[1].semilogy(eps, [max(v, 1e-6) for v in h["ke_over_work"]], ls, lw=1, label=name)
        ax[2].plot(eps, h["bonds_broken"], ls, lw=1, label=name)
    ax[0].set_ylabel("stress / reference peak stress")
    ax[1].set_ylabel("kinetic energy / prescribed work")
    ax[2].set_ylabel("broken interfaces")
    for a in ax:
        a.set_xlabel("strain / reference strain at peak")
        a.grid(True, alpha=0.3)
    ax[0].legend(fontsize=6)
    fig.suptitle("compression 75 x 75 cm, 0.2 1/s: post-peak response against integrator and time step", fontsize=9)
    fig.tight_layout()
    fig.savefig(os.path.join(HERE, "postpeak.png"), dpi=110)


if __name__ == "__main__":
    main()
