"""The paper's rotating-arm table (../shared/reference/paper-table-rotating.csv)
and its closed forms, through the Python API."""
import csv
import math

import numpy as np
import pytest

import momav


def test_rotating_arm_table(shared_reference):
    with open(shared_reference / "paper-table-rotating.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["geometry"] for r in rows] == ["tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot"]
    for row in rows:
        r = momav.efficiency(momav.load_airframe(row["geometry"]))
        assert len(r) == 181 * 181 and (r.rows, r.cols) == (181, 181)
        assert (r.status == "optimal").all()
        s = r.summary()
        assert s["feasible"] == len(r)
        for metric in ("X1", "X2"):
            # The paper prints two decimals, and a maximum above 0.985 as 1.00.
            lo, hi = float(row[metric + "_min"]), float(row[metric + "_max"])
            assert abs(s[metric]["min"] - lo) <= 0.01, (row["geometry"], metric)
            assert abs(s[metric]["max"] - hi) <= 0.01 + (0.005 if hi == 1.0 else 0), (row["geometry"], metric)
            # The summary is the arrays' extremes.
            values = getattr(r, metric)
            assert s[metric]["min"] == values.min() and s[metric]["max"] == values.max()


def test_octahedron_closed_forms():
    # Paper Section II: X2 min with an arm axis vertical = 4 of 6 motors lift = 2/3;
    # X1 min with a face vertical = sqrt(2/3).
    af = momav.load_airframe("oct_rot")
    r = momav.efficiency(af)
    assert np.nanmin(r.X2) == pytest.approx(2 / 3, abs=2e-3)
    assert np.nanmin(r.X1) == pytest.approx(math.sqrt(2 / 3), abs=2e-3)
    h = momav.hover(af, af.arms[0].rotation_axis)
    assert h["X2"] == pytest.approx(2 / 3, abs=1e-7)  # the file's vectors have 12 digits
    # Four motors lift the whole weight, two (on the vertical axis) are idle: 1/4 each.
    assert sorted(h["thrust"]) == pytest.approx([0, 0, 0.25, 0.25, 0.25, 0.25], abs=1e-4)
    w = momav.worst_case(af, "X2")
    assert w["min"] == pytest.approx(2 / 3, abs=1e-3)
    assert w["min"] <= w["grid_min"]
