"""Bad files and arguments raise momav.InputError (a ValueError) naming the
file and the field, with the CLI's message; the interpreter never crashes."""
import pathlib

import pytest

import momav
from conftest import REPO, run_cli


def write_broken(tmp_path, old, new, name="broken.yaml"):
    text = (REPO / "geometries" / "oct_rot.yaml").read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new, 1))
    return path


def nth_position(text, n):
    lines = [l for l in text.splitlines() if "position_m:" in l]
    return lines[n]


@pytest.mark.parametrize("change,field", [
    ("position", "arms[2].position_m"),
    ("unknown", "arms[0].colour"),
    ("spin", "arms[1].spin"),
])
def test_bad_field_is_named(tmp_path, change, field):
    text = (REPO / "geometries" / "oct_rot.yaml").read_text()
    if change == "position":
        line = nth_position(text, 2)
        path = write_broken(tmp_path, line, line.split("position_m:")[0] + "position_m: [1, 2]")
    elif change == "unknown":
        line = nth_position(text, 0)
        path = write_broken(tmp_path, line, line + "\n" + line.split("position_m:")[0].replace("-", " ") + "colour: red")
    else:
        line = nth_position(text, 1)
        path = write_broken(tmp_path, line, line + "\n" + line.split("position_m:")[0].replace("-", " ") + "spin: 2")
    with pytest.raises(momav.InputError) as e:
        momav.load_airframe(path)
    assert isinstance(e.value, ValueError)
    assert e.value.file == str(path) and e.value.field == field
    assert str(e.value).startswith(f"{path}: {field}: ")
    # The CLI says the same, with exit status 2.
    p = run_cli("efficiency", path, "--no-csv", check=False)
    assert p.returncode == 2 and f"momav: error: {e.value}" in p.stderr


def test_missing_file_and_yaml_syntax(tmp_path):
    missing = tmp_path / "nope.yaml"
    with pytest.raises(momav.InputError) as e:
        momav.load_airframe(missing)
    assert e.value.file == str(missing)
    bad = tmp_path / "bad.yaml"
    bad.write_text("arms: [\n  {position_m: [1, 0, 0]\n")
    with pytest.raises(momav.InputError) as e:
        momav.load_airframe(str(bad))
    assert e.value.file == str(bad) and "YAML" in str(e.value)
    with pytest.raises(momav.InputError):
        momav.load_airframe(tmp_path)  # a directory


def test_bad_arguments_name_the_parameter():
    af = momav.load_airframe("oct_fix")
    cases = [
        (dict(objective="fastest"), "objective"),
        (dict(max_thrust_N=-1.0, mass_kg=1.0), "max_thrust_N"),
        (dict(max_thrust_N=5.0, mass_kg=float("nan")), "mass_kg"),
        (dict(max_thrust_N=5.0), "mass_kg"),  # oct_fix has no mass_kg
        (dict(solver="magic"), "solver"),
    ]
    for kw, field in cases:
        with pytest.raises(momav.InputError) as e:
            momav.efficiency(af, grid="paper:30", **kw)
        assert e.value.field == field, kw
    with pytest.raises(momav.InputError) as e:
        momav.efficiency(af, grid="sphere:0")
    assert e.value.field == "grid" and str(e.value).startswith("grid: ")
    with pytest.raises(momav.InputError) as e:
        momav.worst_case(af, metric="X3")
    assert e.value.field == "metric"
    with pytest.raises(momav.InputError) as e:
        momav.hover(af, (0, 0, 0))
    assert e.value.field == "up_body"
    with pytest.raises(momav.InputError) as e:
        momav.feasibility(af, 0.1, mass_kg=1.0)  # total thrust below the weight
    assert e.value.field == "max_thrust_N"
    with pytest.raises(momav.InputError) as e:
        momav.efficiency(momav.load_airframe("oct_rot"), drag=True)
    assert e.value.field == "motor.torque_constant_Nm" and e.value.file.endswith("oct_rot.yaml")
    # InputError is an ordinary, constructible exception class of the module.
    assert issubclass(momav.InputError, ValueError) and momav.InputError.__module__ == "momav"
    assert momav.InputError("m", "f.yaml", "x").field == "x"
