"""Shared set-up of the dem2d package's tests (ctest -L python; docs/python.md).

The package is imported from the source tree (python/). The tests on real tool output run
dem-mesh and dem-solve on a tiny tension plate; the tools come from DEM2D_BIN (ctest sets it to
the build's bin/), else build/release/bin; without them those tests are skipped.
"""
import os
import subprocess
import sys

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(REPO, "python"))

# The tiny plate: 6 cm x 6 cm, 36 particles of 1 cm² (the §4 tension scene, fast and short).
TINY_WIDTH = 0.06
TINY_HEIGHT = 0.06


def _bin_dir():
    d = os.environ.get("DEM2D_BIN") or os.path.join(REPO, "build", "release", "bin")
    return d if all(os.access(os.path.join(d, t), os.X_OK) for t in ("dem-mesh", "dem-solve")) else None


@pytest.fixture(scope="session")
def tiny_run(tmp_path_factory):
    """Run directory of a tiny strain-driven tension test (to 10 % of its peak) with two gauge columns."""
    bin_dir = _bin_dir()
    if bin_dir is None:
        pytest.skip("dem-mesh/dem-solve not built (set DEM2D_BIN)")
    work = tmp_path_factory.mktemp("tiny")
    mesh = str(work / "mesh.vtp")
    run = str(work / "run")
    subprocess.run([os.path.join(bin_dir, "dem-mesh"), "--config", os.path.join(REPO, "configs/mesh/plate_40x40.yaml"),
                    "--set", "domain.width=%g" % TINY_WIDTH, "--set", "domain.height=%g" % TINY_HEIGHT,
                    "--set", "output.file=" + mesh], check=True, capture_output=True)
    subprocess.run([os.path.join(bin_dir, "dem-solve"), "--config", os.path.join(REPO, "configs/tests/tension_40x40.yaml"),
                    "--set", "mesh.file=" + mesh, "--set", "output.run_dir=" + run,
                    "--set", "uniaxial.gauge_length=0.02", "--set", "uniaxial.strain_rate=2.0",
                    "--set", "uniaxial.ramp_time=1e-4", "--set", "time.end=2e-3", "--set", "output.history_every=20",
                    "--set", "output.snapshot_every=500"], check=True, capture_output=True)
    return run
