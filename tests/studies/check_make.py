#!/usr/bin/python3
"""Checks of the studies' Makefile that need no simulation.

    check_make.py list-full STUDIES_DIR OUT BIN
        `make -n VARIANT=full` lists one dem-solve per expected run of the
        paper's studies, and nothing else.
    check_make.py dependants STUDIES_DIR OUT BIN
        On an up-to-date quick study tree (`make -q` succeeds): pretending a
        base config changed (`make -W`) reruns exactly the steps that include
        it; pretending a study description changed reruns nothing (configs are
        rewritten only when their content changes); touching one generated run
        config makes only that run out of date, and `make` reruns only it.
    check_make.py settings STUDIES_DIR OUT BIN
        SETTINGS=paper generates the paper's integrator into every run config
        (Gear 6 at 5e-7 s; the §5 studies Verlet at 0.5 of its limit, no rate
        control; generated into OUT-paper), the default (into OUT) leaves the
        scene configs' own; an unknown SETTINGS is refused.
"""
import argparse
import os
import re
import subprocess
import sys

_REPO_PYTHON = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python")
if os.path.isdir(os.path.join(_REPO_PYTHON, "dem2d")):
    sys.path.insert(0, _REPO_PYTHON)  # the source tree's package; else the installed one
from dem2d.config import resolved_yaml  # noqa: E402  (the include merge the tools do)

EXPECTED_FULL = {
    "tension_size": ["h10", "h20", "h30", "h40", "h64", "h72"],
    "compression_platens": ["unrestricted", "restricted"],
    "micro_compression": ["s1", "s2", "s3", "s4", "s5", "s6", "s7"],
    "micro_tension": ["d10", "d50", "d90"],
    "beams_vs_interfaces": ["tension_interface", "tension_beam", "compression_interface", "compression_beam"],
}


def make(studies, out, bin_dir, *args, variant="quick"):
    cmd = ["make", "-C", studies, "VARIANT=" + variant, "OUT=" + out, "BIN=" + bin_dir] + list(args)
    return subprocess.run(cmd, capture_output=True, text=True)


def steps(text, tool):
    return sorted(set(re.findall(r"\[%s\] ([\w/]+)" % tool, text)))


def fail(msg):
    print("FAILED: " + msg)
    sys.exit(1)


def list_full(studies, out, bin_dir):
    r = make(studies, out, bin_dir, "-n", variant="full")
    if r.returncode != 0:
        fail("make -n VARIANT=full: %s" % r.stderr)
    want = sorted("%s/%s" % (s, n) for s, runs in EXPECTED_FULL.items() for n in runs)
    got = steps(r.stdout, "dem-solve")
    if got != want:
        fail("dem-solve runs listed by make -n:\n  got  %s\n  want %s" % (got, want))
    posts = steps(r.stdout, "dem-post")
    if posts != want:
        fail("dem-post runs: %s" % posts)
    # Specimens: 6 plates + 1 plate + 7 seeds (mesh and microstructure) + 1 sample + 1 plate.
    meshes, micros = steps(r.stdout, "dem-mesh"), steps(r.stdout, "dem-microstructure")
    if len(meshes) != 16 or len(micros) != 8:
        fail("specimens: %d meshes (want 16), %d microstructures (want 8)" % (len(meshes), len(micros)))
    print("ok: make -n VARIANT=full lists %d runs, %d meshes, %d microstructures" % (len(got), len(meshes), len(micros)))


def dependants(studies, out, bin_dir):
    root = os.path.dirname(os.path.abspath(studies))
    if make(studies, out, bin_dir, "-q").returncode != 0:
        fail("the quick studies are not up to date (make -q) before the test")
    # A base mesh config: the 40x40 plate is used by tension_size/h40, compression_platens and beams_vs_interfaces.
    r = make(studies, out, bin_dir, "-n", "-W", os.path.join(root, "configs/mesh/plate_40x40.yaml"))
    want = sorted(["tension_size/h40", "compression_platens/unrestricted", "compression_platens/restricted"] +
                  ["beams_vs_interfaces/" + n for n in EXPECTED_FULL["beams_vs_interfaces"]])
    if steps(r.stdout, "dem-solve") != want:
        fail("after changing plate_40x40.yaml make would rerun %s, want %s" % (steps(r.stdout, "dem-solve"), want))
    if sorted(steps(r.stdout, "dem-mesh")) != ["beams_vs_interfaces/plate", "compression_platens/plate",
                                               "tension_size/h40"]:
        fail("meshes rerun: %s" % steps(r.stdout, "dem-mesh"))
    print("ok: plate_40x40.yaml -> %d runs" % len(want))
    # A material config: the §5 set is used by the two microstructure studies only.
    r = make(studies, out, bin_dir, "-n", "-W", os.path.join(root, "configs/materials/paper-s5-microstructure.yaml"))
    got = steps(r.stdout, "dem-solve")
    if sorted({g.split("/")[0] for g in got}) != ["micro_compression", "micro_tension"] or len(got) != 10 \
            or steps(r.stdout, "dem-mesh"):
        fail("after changing paper-s5-microstructure.yaml make would rerun %s" % got)
    print("ok: paper-s5-microstructure.yaml -> %d runs, no mesh" % len(got))
    # The description itself: nothing, since no generated config changes.
    r = make(studies, out, bin_dir, "-q", "-W", os.path.join(studies, "descriptions/tension_size.yaml"))
    if r.returncode != 0:
        fail("a description whose generated configs did not change makes the tree out of date")
    print("ok: an unchanged description reruns nothing")
    # A generated run config, really touched: only that run (and the report) are out of date.
    cfg = os.path.join(out, "tension_size/runs/h10/solve.yaml")
    os.utime(cfg, None)
    r = make(studies, out, bin_dir, "-n")
    if steps(r.stdout, "dem-solve") != ["tension_size/h10"] or steps(r.stdout, "dem-mesh"):
        fail("after touching %s make -n lists %s" % (cfg, steps(r.stdout, "dem-solve")))
    if make(studies, out, bin_dir, "-q").returncode == 0:
        fail("make -q says up to date after touching a run config")
    r = make(studies, out, bin_dir)
    if r.returncode != 0 or steps(r.stdout, "dem-solve") != ["tension_size/h10"]:
        fail("make after the touch reran %s (%s)" % (steps(r.stdout, "dem-solve"), r.stderr[-500:]))
    if make(studies, out, bin_dir, "-q").returncode != 0:
        fail("not up to date after rerunning the touched run")
    print("ok: touching one run config reran only that run")


def settings(studies, out, bin_dir):
    def solve_keys(root, study, run):
        return resolved_yaml(os.path.join(root, study, "runs", run, "solve.yaml"))

    paper = out + "-paper"
    for target, extra in ((out, []), (paper, ["SETTINGS=paper"])):
        r = make(studies, target, bin_dir, "-n", *extra, variant="full")
        if r.returncode != 0:
            fail("make -n VARIANT=full %s: %s" % (" ".join(extra), r.stderr[-500:]))
    for study, run in (("tension_size", "h40"), ("compression_platens", "unrestricted")):
        d, p = solve_keys(out, study, run), solve_keys(paper, study, run)
        if d.get("integrator", {}).get("scheme") == "gear6" or "dt" in d.get("time", {}):
            fail("%s/%s: the default settings carry the paper's integrator: %s" % (study, run, d.get("integrator")))
        if p["integrator"]["scheme"] != "gear6" or float(p["time"]["dt"]) != 5e-7:
            fail("%s/%s: SETTINGS=paper is not Gear 6 at 5e-7 s: %s %s" % (study, run, p["integrator"], p["time"]))
    d, p = solve_keys(out, "micro_compression", "s1"), solve_keys(paper, "micro_compression", "s1")
    if d["loading"]["rate_control"] != "kinetic_share":
        fail("micro_compression: the default has no adaptive loading rate: %s" % d.get("loading"))
    if p["loading"]["rate_control"] != "off" or float(p["time"]["dt_fraction"]) != 0.5:
        fail("micro_compression: SETTINGS=paper is not the pre-issue-20 setting: %s %s" % (p["loading"], p["time"]))
    r = make(studies, out, bin_dir, "-n", "SETTINGS=fast", variant="full")
    if r.returncode == 0 or "SETTINGS must be default or paper" not in r.stderr:
        fail("SETTINGS=fast was not refused: %s" % r.stderr[-300:])
    print("ok: SETTINGS=paper gives the paper's integrator, the default the scene configs'")


if __name__ == "__main__":
    modes = {"list-full": list_full, "dependants": dependants, "settings": settings}
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("mode", choices=sorted(modes))
    ap.add_argument("studies_dir")
    ap.add_argument("out")
    ap.add_argument("bin")
    a = ap.parse_args()
    modes[a.mode](a.studies_dir, a.out, a.bin)
