#!/usr/bin/python3
"""Work-precision sweep (issue 9 §1) on the reduced tension plate
bench/perf/tension_10x10.yaml: runs dem-solve with the knobs that trade
accuracy for time and writes, per run, the CPU time and the errors against a
reference run (small Δt, Gear 6) in peak stress, strain at peak, the whole
stress-strain curve (relative L2 over the reference's strain range) and the
energy balance (max |energy_error| / final prescribed work).
The full-size study (40 × 40 cm tension, 75 × 75 cm compression) and the choice of the
default settings: bench/accuracy/work_precision.py, docs/accuracy.md.

Sample run (from the repository root, after building build/perf):
    /usr/bin/python3 bench/perf/work_precision.py [BUILD_DIR]
Writes bench/perf/work_precision.csv and bench/perf/work_precision.png.
With WP_REUSE=1, runs whose history.csv exists and whose times are in the
previous work_precision.csv are not run again (their errors are recomputed).
"""
import csv, math, os, resource, subprocess, sys, time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "perf")
SOLVE = os.path.join(BUILD, "bin", "dem-solve")
CONFIG = os.path.join(ROOT, "bench", "perf", "tension_10x10.yaml")
OUT = os.path.join(ROOT, "out", "perf", "wp")
WIDTH = HEIGHT = 0.10  # m

# name, overrides
RUNS = [
    ("reference gear6 dt=0.05", ["time.dt_fraction=0.05"]),
    ("gear6 dt=0.1", ["time.dt_fraction=0.1"]),
    ("gear6 dt=0.25", ["time.dt_fraction=0.25"]),
    ("gear6 dt=0.5", ["time.dt_fraction=0.5"]),
    ("gear6 dt=1.0", ["time.dt_fraction=1.0"]),
    ("gear6 dt=2.0", ["time.dt_fraction=2.0"]),
    ("paper gear6 dt=5e-7 s", ["time.dt=5e-7"]),
    ("verlet dt=0.1", ["integrator.scheme=verlet", "time.dt_fraction=0.1"]),
    ("verlet dt=0.25", ["integrator.scheme=verlet", "time.dt_fraction=0.25"]),
    ("verlet dt=0.5", ["integrator.scheme=verlet", "time.dt_fraction=0.5"]),
    ("verlet dt=1.0", ["integrator.scheme=verlet", "time.dt_fraction=1.0"]),
    ("gear6 dt=0.5 n_ip=4", ["time.dt_fraction=0.5", "bonds.n_ip=4"]),
    ("verlet dt=0.5 n_ip=4", ["integrator.scheme=verlet", "time.dt_fraction=0.5", "bonds.n_ip=4"]),
]


CSV = os.path.join(ROOT, "bench", "perf", "work_precision.csv")


def previous_times():
    if os.environ.get("WP_REUSE") != "1" or not os.path.exists(CSV):
        return {}
    rows = [l for l in open(CSV) if not l.startswith("#")]
    return {r["run"]: r for r in csv.DictReader(rows) if r["status"] == "ok"}


PREVIOUS = previous_times()


def read_curve(run_dir):
    hist = os.path.join(run_dir, "history.csv")
    if not os.path.exists(hist):
        return None
    rows = list(csv.reader(open(hist)))
    head, data = rows[0], [[float(v) for v in r] for r in rows[1:]]
    col = {h: k for k, h in enumerate(head)}
    strain = [r[col["top_displacement_y [m]"]] / HEIGHT for r in data]
    stress = [-r[col["top_reaction_y [N/m]"]] / WIDTH for r in data]
    err = [abs(r[col["energy_error [J/m]"]]) for r in data]
    work = max(abs(data[-1][col["prescribed_work [J/m]"]]), 1e-30)
    return strain, stress, max(err) / work


def run(name, overrides):
    run_dir = os.path.join(OUT, name.replace(" ", "_").replace("=", "").replace("/", ""))
    if name in PREVIOUS and os.path.exists(os.path.join(run_dir, "history.csv")):
        prev = PREVIOUS[name]
        return "ok", float(prev["wall_s"]), float(prev["cpu_s"]), read_curve(run_dir)
    cmd = [SOLVE, "--config", CONFIG, "--force", "--set", "output.run_dir=" + run_dir]
    for o in overrides:
        cmd += ["--set", o]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.time()
    p = subprocess.run(cmd, env=env, capture_output=True, text=True)
    wall = time.time() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    status = "ok" if p.returncode == 0 else "exit %d: %s" % (p.returncode, p.stderr.strip().splitlines()[-1:])
    return status, wall, cpu, read_curve(run_dir) if p.returncode == 0 else None


def interp(xs, ys, x):
    if x <= xs[0]:
        return ys[0]
    for k in range(1, len(xs)):
        if xs[k] >= x:
            t = (x - xs[k - 1]) / (xs[k] - xs[k - 1]) if xs[k] > xs[k - 1] else 0.0
            return ys[k - 1] + t * (ys[k] - ys[k - 1])
    return ys[-1]


def relative_l2(ref_x, ref_y, x, y):
    # Trapezoidal L2 norm of the difference over the reference's points,
    # relative to the reference's own norm.
    num = den = 0.0
    for k in range(1, len(ref_x)):
        h = ref_x[k] - ref_x[k - 1]
        d0 = interp(x, y, ref_x[k - 1]) - ref_y[k - 1]
        d1 = interp(x, y, ref_x[k]) - ref_y[k]
        num += 0.5 * h * (d0 * d0 + d1 * d1)
        den += 0.5 * h * (ref_y[k - 1] ** 2 + ref_y[k] ** 2)
    return math.sqrt(num / den) if den > 0 else float("nan")


def main():
    os.makedirs(OUT, exist_ok=True)
    results = []
    ref = None
    for name, ov in RUNS:
        status, wall, cpu, curve = run(name, ov)
        if ref is None:
            ref = curve
        row = {"run": name, "status": status, "wall_s": wall, "cpu_s": cpu}
        if curve is not None and ref is not None:
            strain, stress, ebal = curve
            kp = max(range(len(stress)), key=lambda k: stress[k])
            kr = max(range(len(ref[1])), key=lambda k: ref[1][k])
            row["peak_stress_Pa"] = stress[kp]
            row["err_peak_stress"] = abs(stress[kp] / ref[1][kr] - 1.0)
            row["err_strain_at_peak"] = abs(strain[kp] / ref[0][kr] - 1.0)
            row["err_curve_l2"] = relative_l2(ref[0], ref[1], strain, stress)
            row["energy_balance"] = ebal
        results.append(row)
        print(row, flush=True)
    keys = ["run", "status", "wall_s", "cpu_s", "peak_stress_Pa", "err_peak_stress", "err_strain_at_peak",
            "err_curve_l2", "energy_balance"]
    machine = subprocess.run([os.path.join(ROOT, "scripts", "machine-info.sh")], capture_output=True,
                             text=True).stdout.strip()
    load = open("/proc/loadavg").read().split()[:3]
    with open(CSV, "w") as f:
        f.write("# work_precision.py on bench/perf/tension_10x10.yaml, one thread; machine: %s\n" % machine)
        f.write("# load average at the end: %s (shared machine: CPU time is the robust measure)\n" % " ".join(load))
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in results:
            w.writerow({k: r.get(k, "") for k in keys})
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for r in results[1:]:
            if "err_curve_l2" not in r:
                continue
            m = "o" if r["run"].startswith("gear6") else ("s" if "verlet" in r["run"] else "*")
            for a, key in ((ax[0], "err_peak_stress"), (ax[1], "err_curve_l2")):
                a.loglog(r["cpu_s"], max(r[key], 1e-6), m)
                a.annotate(r["run"], (r["cpu_s"], max(r[key], 1e-6)), fontsize=6)
        ax[0].set_ylabel("relative error in peak stress")
        ax[1].set_ylabel("relative L2 error over the curve")
        for a in ax:
            a.set_xlabel("CPU time [s]")
            a.grid(True, which="both", alpha=0.3)
        fig.suptitle("work-precision, tension plate 10x10 cm (reference: gear6, dt = 0.05 dt_crit)")
        fig.tight_layout()
        fig.savefig(os.path.join(ROOT, "bench", "perf", "work_precision.png"), dpi=120)
    except ImportError:
        print("matplotlib not available: no figure", file=sys.stderr)


if __name__ == "__main__":
    main()
