"""momav.Allocator against `momav allocate --json` for the same input, and the
wrench it achieves against the request."""
import numpy as np
import pytest

import momav
from conftest import run_cli_json

CASES = [
    # orientation roll,pitch,yaw (deg), force (N), torque (Nm), rate (Hz), allocator
    ((0, 0, 0), None, (0, 0, 0), 250, "sqp"),
    ((30, 20, 10), (1.0, -2.0, 26.0), (0.1, 0.0, -0.2), 250, "sqp"),
    ((-120, 65, 40), (0.0, 3.0, 24.0), (0.0, 0.3, 0.0), 500, "sqp"),
    ((45, -30, 0), (2.0, 0.0, 25.0), (0.0, 0.0, 0.1), 250, "pinv"),
]


def fmt(v):
    return ",".join(repr(float(x)) for x in v)


@pytest.mark.parametrize("rpy,force,torque,rate,kind", CASES)
def test_allocate_equals_cli_json(rpy, force, torque, rate, kind):
    af = momav.load_airframe("momav")
    if force is None:  # the CLI's default: hover
        force = (0.0, 0.0, af.mass_kg * af.gravity_m_s2)
    cli = run_cli_json("allocate", "--geometry", "momav", "--orientation", fmt(rpy), "--force", fmt(force),
                       "--torque", fmt(torque), "--rate", rate, "--allocator", kind)
    alloc = momav.Allocator(af, kind)
    out = alloc.allocate(momav.quaternion(*rpy), force, torque, 1.0 / rate)
    assert out["allocator"] == cli["allocator"] and out["status"] == cli["status"]
    assert out["iterations"] == cli["iterations"]
    for key in ("throttle", "arm_angle_deg", "thrust_N", "force_world_N", "torque_world_Nm"):
        np.testing.assert_allclose(out[key], cli[key], rtol=1e-12, atol=1e-12, err_msg=key)
    for key in ("residual", "objective"):
        assert out[key] == pytest.approx(cli[key], rel=1e-9, abs=1e-12), key
    np.testing.assert_allclose(np.degrees(out["arm_angle_rad"]), out["arm_angle_deg"], rtol=1e-15)
    # Independent check: the achieved wrench is the requested one (allocator tolerance 1e-3).
    assert ((0 <= out["throttle"]) & (out["throttle"] <= 1)).all()
    if out["status"] == "converged":
        np.testing.assert_allclose(out["force_world_N"], force, atol=5e-3)
        np.testing.assert_allclose(out["torque_world_Nm"], torque, atol=5e-3)


def test_rotation_matrix_input_and_reset():
    af = momav.load_airframe("momav")
    q = momav.quaternion(10, -40, 75)
    w, x, y, z = q
    R = np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
                  [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
                  [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]])
    F, M = (0.5, 0.5, 25.0), (0.0, 0.0, 0.0)
    a = momav.Allocator(af)
    first = a.allocate(q, F, M, 0.004)
    b = momav.Allocator(af)
    np.testing.assert_allclose(b.allocate(R, F, M, 0.004)["throttle"], first["throttle"], atol=1e-9)
    a.allocate(momav.quaternion(60, 0, 0), F, M, 0.004)  # warm start moves on
    assert a.stats["solves"] == 2
    a.reset()
    assert a.stats["solves"] == 0
    np.testing.assert_allclose(a.allocate(q, F, M, 0.004)["throttle"], first["throttle"], rtol=0, atol=0)


def test_allocator_needs_rotating_arms():
    with pytest.raises(momav.InputError):
        momav.Allocator(momav.load_airframe("oct_fix"))
    a = momav.Allocator(momav.load_airframe("momav"))
    with pytest.raises(momav.InputError) as e:
        a.allocate((0, 0, 0, 0), (0, 0, 25), (0, 0, 0), 0.004)
    assert e.value.field == "q"
    with pytest.raises(momav.InputError) as e:
        a.allocate((1, 0, 0, 0), (0, 0, float("nan")), (0, 0, 0), 0.004)
    assert e.value.field == "force_world_N"
    with pytest.raises(momav.InputError) as e:
        a.allocate((1, 0, 0, 0), (0, 0, 25), (0, 0, 0), 0.0)
    assert e.value.field == "dt_s"


def test_allocator_takes_its_section_from_the_file_as_loaded(tmp_path):
    """The airframe file is read once: momav.Allocator uses the `allocator:` section
    of the document load_airframe read, not what the file holds later."""
    import pathlib
    src = (pathlib.Path(momav.load_airframe("momav").file)).read_text()
    assert "  upl: 0.05" in src
    narrow = src.replace("  upl: 0.05", "  upl: 0.45")  # throttle band lower edge raised
    path = tmp_path / "af.yaml"
    path.write_text(narrow)
    af = momav.load_airframe(str(path))
    narrow_settings = tmp_path / "narrow.yaml"
    narrow_settings.write_text(narrow)
    path.write_text(src)  # the file changes after loading
    q, F, M = momav.quaternion(20, 10, 0), (0.0, 0.0, 25.0), (0.0, 0.0, 0.0)
    as_loaded = momav.Allocator(af).allocate(q, F, M, 0.004)
    explicit = momav.Allocator(af, settings_file=str(narrow_settings)).allocate(q, F, M, 0.004)
    np.testing.assert_allclose(as_loaded["throttle"], explicit["throttle"], rtol=0, atol=0)
    # and the section does matter: the file's later text gives other throttles
    later = momav.Allocator(af, settings_file=str(path)).allocate(q, F, M, 0.004)
    assert np.abs(later["throttle"] - as_loaded["throttle"]).max() > 1e-3
    path.unlink()  # the model needs the file no more
    np.testing.assert_allclose(momav.Allocator(af).allocate(q, F, M, 0.004)["throttle"], as_loaded["throttle"],
                               rtol=0, atol=0)
