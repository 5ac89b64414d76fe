"""Which Δw a study run takes: column gauges in tension, else dem-solve's dw_rows, else the
elongation less its elastic part (docs/studies.md, "Measurements and their definitions")."""
import json

import pytest

from dem2d.study_run import Run

# A 0.4 m × 0.4 m plate: strain rows 0 … 3e-4, stress up to 3 MPa at row 2 (E0 = 2e6/1e-4 = 20 GPa).
ROWS = {"step": [0, 100, 200, 300], "time": [0, 1e-4, 2e-4, 3e-4], "strain": [0, 1e-4, 2e-4, 3e-4],
        "stress": [0, 2e6, 3e6, 1e6]}


def make_run(tmp_path, extra, compression=False):
    spec = tmp_path / "specimen"
    spec.mkdir(exist_ok=True)
    (spec / "mesh.yaml").write_text("domain: {width: 0.4, height: 0.4}\n")
    run = tmp_path / "runs" / "r1"
    (run / "run").mkdir(parents=True, exist_ok=True)
    cols = dict(ROWS, **extra)
    sign = -1 if compression else 1
    for k in ("strain", "stress"):
        cols[k] = [sign * v for v in cols[k]]
    names = list(cols)
    lines = ["# a hand-written history", ",".join("%s [1]" % n for n in names)]
    lines += [",".join(repr(float(cols[n][i])) for n in names) for i in range(4)]
    (run / "run" / "history.csv").write_text("\n".join(lines) + "\n")
    (run / "solve.log").write_text("profile: 300 steps, 0.5 s (600 steps/s)\n")
    meta = {"name": "r1", "label": "①", "dir": str(run), "specimen": str(spec)}
    json.dumps(meta)
    return Run(meta)


def test_curves_peak_and_profile(tmp_path):
    r = make_run(tmp_path, {})
    assert (r.width, r.height) == (0.4, 0.4)
    assert r.ipeak == 2 and r.peak == 3e6 and r.peak_strain == 2e-4
    assert r.E0 == pytest.approx(2e10, rel=1e-12)
    assert (r.steps_per_second, r.seconds, r.steps) == (600.0, 0.5, 300)
    assert r.final_fraction() == pytest.approx(1 / 3, rel=1e-12)
    assert r.post_peak_strain_to(0.5) == pytest.approx(1e-4, rel=1e-12)


def test_without_gauges_the_elongation_less_its_elastic_part(tmp_path):
    r = make_run(tmp_path, {})
    # ε·H − σ·H/E0 with H = 0.4 m, E0 = 20 GPa: 0, 0, 80 − 60, 120 − 20 µm
    assert r.dw == pytest.approx([0, 0, 20e-6, 100e-6], abs=1e-15)
    assert r.dw_source.startswith("elongation less")


def test_rows_rule(tmp_path):
    r = make_run(tmp_path, {"dw_rows": [0, 1e-6, 5e-6, 50e-6]})
    assert r.dw == [0, 1e-6, 5e-6, 50e-6] and r.dw_source == "dw_rows column"


def test_column_gauges_win_in_tension(tmp_path):
    extra = {"dw_rows": [0, 1e-6, 5e-6, 50e-6],
             "col0_gauge_0_inelastic": [0, 0, 1e-6, 2e-6], "col0_gauge_1_inelastic": [0, 1e-6, 10e-6, 90e-6],
             "col1_gauge_0_inelastic": [0, 1e-6, 4e-6, 70e-6], "col1_gauge_1_inelastic": [0, 0, 0, 1e-6]}
    r = make_run(tmp_path, extra)
    assert r.dw == pytest.approx([0, 1e-6, 7e-6, 80e-6], rel=1e-12)  # mean of col0 gauge 1, col1 gauge 0
    assert r.dw_source.startswith("column gauges (2 columns")


def test_compression_positive_and_no_column_rule(tmp_path):
    extra = {"dw_rows": [0, 1e-6, 5e-6, 50e-6], "col0_gauge_0_inelastic": [0, 1e-6, 2e-6, 3e-6]}
    r = make_run(tmp_path, extra, compression=True)
    assert r.compression and r.peak == 3e6
    assert r.dw_source == "dw_rows column"


def test_a_resumed_run_counts_all_its_steps(tmp_path):
    # Continued with --restart after step 200: the last process's profile line covers only the
    # 100 steps it took (its rate stays the rate); status.txt counts the whole run.
    make_run(tmp_path, {})
    run_dir = tmp_path / "runs" / "r1"
    (run_dir / "solve.log").write_text("profile: 100 steps, 0.25 s (400 steps/s)\n")
    (run_dir / "run" / "status.txt").write_text(
        "completed: reached time.end at step 300, t = 0.0003 s; energy balance error 1.0e-09 J/m\n")
    r = Run({"name": "r1", "label": "①", "dir": str(run_dir), "specimen": str(tmp_path / "specimen")})
    assert r.steps == 300
    assert r.steps_per_second == 400.0 and r.seconds == 0.25
