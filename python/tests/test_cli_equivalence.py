"""The Python API gives the CLI's numbers: efficiency arrays equal to the CSV
maps and summary() equal to --json; worst_case equal to `worst-case --json`;
feasibility equal to `feasibility --json` and its CSV."""
import csv

import numpy as np
import pytest

import momav
from conftest import run_cli, run_cli_json


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    assert rows
    return rows


def column(rows, name):
    return np.array([float(r[name]) if r[name] != "" else np.nan for r in rows])


EFFICIENCY_CASES = [
    # (geometry, CLI options, Python keyword arguments)
    ("oct_rot", ["--grid", "paper:10"], dict(grid="paper:10")),
    ("odar_fix", ["--grid", "sphere:700", "--objective", "minmax"], dict(grid="sphere:700", objective="minmax")),
    ("hex_fix", ["--grid", "paper:12", "--unidirectional", "--max-thrust", "4", "--mass", "1"],
     dict(grid="paper:12", unidirectional=True, max_thrust_N=4.0, mass_kg=1.0)),
]


@pytest.mark.parametrize("geometry,cli,kw", EFFICIENCY_CASES, ids=[c[0] for c in EFFICIENCY_CASES])
def test_efficiency_equals_cli_csv_and_json(tmp_path, geometry, cli, kw):
    out = run_cli_json("efficiency", geometry, *cli, "--out", tmp_path)
    assert len(out) == 1
    cli_summary = out[0]
    rows = read_csv(cli_summary.pop("csv"))

    r = momav.efficiency(momav.load_airframe(geometry), **kw)
    assert r.summary() == cli_summary
    n = len(momav.load_airframe(geometry))
    assert r.thrust.shape == (len(rows), n) and r.up.shape == (len(rows), 3)
    # The CSV prints angles with 6 significant digits and the rest with 9 decimals.
    for name in ("roll_deg", "pitch_deg", "yaw_deg"):
        np.testing.assert_allclose(getattr(r, name), column(rows, name), rtol=5e-6, atol=1e-12)
    for k, axis in enumerate("xyz"):
        np.testing.assert_allclose(r.up[:, k], column(rows, "up_" + axis), rtol=0, atol=5.1e-10)
    assert list(r.status) == [row["status"] for row in rows]
    for name in ("X1", "X2"):
        np.testing.assert_allclose(getattr(r, name), column(rows, name), rtol=0, atol=5.1e-10)
    optimal = r.status == "optimal"
    if optimal.any():
        for i in range(n):
            np.testing.assert_allclose(r.thrust[:, i], column(rows, f"thrust_per_weight_{i}"), rtol=0, atol=5.1e-10)
    assert np.isnan(r.thrust[~optimal]).all()
    if geometry == "hex_fix":  # a case with both answers, so the NaN rows are tested
        assert 0 < optimal.sum() < len(r)


def test_hover_equals_efficiency_rows():
    af = momav.load_airframe("hex_fix")
    kw = dict(unidirectional=True, max_thrust_N=4.0, mass_kg=1.0)
    r = momav.efficiency(af, grid="paper:30", **kw)
    for k in range(0, len(r), 7):
        h = momav.hover(af, r.up[k], **kw)
        assert h["status"] == r.status[k]
        if h["status"] == "optimal":
            np.testing.assert_array_equal(h["thrust"], r.thrust[k])
            assert (h["X1"], h["X2"]) == (r.X1[k], r.X2[k])
            # Forces sum to the weight along up with zero torque (units of the weight).
            forces = h["forces"]
            np.testing.assert_allclose(forces.sum(axis=0), r.up[k], atol=1e-9)
            np.testing.assert_allclose(np.cross(af.positions, forces).sum(axis=0), 0, atol=1e-9)
            np.testing.assert_allclose(h["thrust_N"], h["thrust"] * 1.0 * af.gravity_m_s2)


@pytest.mark.parametrize("geometry,metric", [("oct_rot", "X1"), ("cub_fix", "X2")])
def test_worst_case_equals_cli_json(geometry, metric):
    cli = run_cli_json("worst-case", geometry, "--metric", metric, "--seed-grid", "paper:6")
    py = momav.worst_case(momav.load_airframe(geometry), metric, seed_grid="paper:6")
    assert py == cli
    assert set(py) >= {"min", "roll_deg", "pitch_deg", "gravity_body"}
    # The reported orientation is where the metric takes the reported value.
    h = momav.hover(momav.load_airframe(geometry), -np.array(py["gravity_body"]))
    assert h[metric] == pytest.approx(py["min"], abs=1e-9)
    assert np.array(momav.up_in_body(py["roll_deg"], py["pitch_deg"])) == pytest.approx(-np.array(py["gravity_body"]), abs=1e-9)


def test_feasibility_equals_cli(tmp_path):
    args = ["oct_fix", "--mass", "1", "--max-thrust", "4.5", "--grid", "paper:10"]
    p = run_cli("feasibility", *args, "--out", tmp_path, "--json", check=False)
    assert p.returncode == 3  # some orientations cannot hover: the CLI's "no"
    import json
    cli = json.loads(p.stdout)
    rows = read_csv(cli.pop("csv"))
    r = momav.feasibility(momav.load_airframe("oct_fix"), 4.5, mass_kg=1.0, grid="paper:10")
    assert r.summary() == cli
    assert not r.all_feasible and 0 < (r.status == "optimal").sum() < len(r)
    assert list(r.status) == [row["status"] for row in rows]
    for name in ("X1", "X2"):
        np.testing.assert_allclose(getattr(r, name), column(rows, name), rtol=0, atol=5.1e-10)
    for name in ("force_margin_N", "torque_margin_Nm"):
        np.testing.assert_allclose(getattr(r, name), column(rows, name), rtol=5e-9, atol=1e-12)
    for i in range(len(momav.load_airframe("oct_fix"))):
        np.testing.assert_allclose(r.thrust_N[:, i], column(rows, f"thrust_N_{i}"), rtol=5e-9, atol=1e-12)
    # Feasible means within the limit.
    assert np.nanmax(r.thrust_N) <= 4.5 + 1e-6
