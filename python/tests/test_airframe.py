"""momav.Airframe: the file's geometry as numpy arrays and the effectiveness
matrix, checked against closed forms (columns (n, r x n), hover balance)."""
import numpy as np
import pytest

import momav


def test_fields_of_a_rotating_airframe():
    af = momav.load_airframe("momav")
    assert af.name == "momav" and len(af) == af.arm_count == 6 and af.all_rotating
    assert af.dof == 12 and af.mass_kg == pytest.approx(2.5)
    assert af.positions.shape == af.axes.shape == af.directions.shape == (6, 3)
    assert [a.kind for a in af.arms] == af.kinds == ["rotating"] * 6
    np.testing.assert_allclose(np.linalg.norm(af.axes, axis=1), 1)
    np.testing.assert_allclose(np.einsum("ij,ij->i", af.axes, af.directions), 0, atol=1e-12)
    for i, arm in enumerate(af.arms):
        np.testing.assert_array_equal(arm.position_m, af.positions[i])
        np.testing.assert_allclose(arm.thrust_at_angle(np.pi / 2), np.cross(arm.rotation_axis, arm.thrust_at_zero),
                                   atol=1e-15)
    assert af.thrust_constant_N > 0 and af.torque_constant_Nm is not None


def test_fixed_arm_effectiveness_is_direction_and_moment():
    af = momav.load_airframe("odar_fix")
    assert af.all_fixed and np.isnan(af.rotation_axes).all()
    E = af.effectiveness()
    assert E.shape == (6, len(af))
    np.testing.assert_allclose(E[:3], af.directions.T, atol=1e-15)
    np.testing.assert_allclose(E[3:], np.cross(af.positions, af.directions).T, atol=1e-15)
    np.testing.assert_allclose(af.effectiveness(up=(1, 2, 3)), E)  # fixed arms: up does not matter
    np.testing.assert_allclose(af.force_effectiveness(), E)


@pytest.mark.parametrize("up", [(0, 0, 1), (0.3, -0.5, 0.8), (1, 0, 0)])
def test_rotating_effectiveness_balances_hover(up):
    af = momav.load_airframe("oct_rot")
    u = np.array(up, float) / np.linalg.norm(up)
    E = af.effectiveness(up)
    assert E.shape == (6, 6)
    h = momav.hover(af, up)
    np.testing.assert_allclose(E @ h["thrust"], np.r_[u, 0, 0, 0], atol=1e-9)
    # Each column's force is a unit vector in its arm's plane (orthogonal to the rotation axis).
    np.testing.assert_allclose(np.linalg.norm(E[:3], axis=0), 1)
    np.testing.assert_allclose(np.einsum("ij,ji->i", af.axes, E[:3]), 0, atol=1e-12)
    np.testing.assert_allclose(E[3:], np.cross(af.positions, E[:3].T).T, atol=1e-12)
    # The 6 x dof linear map gives the same wrench for the force coordinates.
    np.testing.assert_allclose(af.force_effectiveness() @ h["w"], np.r_[u, 0, 0, 0], atol=1e-9)


def test_docstrings_everywhere():
    public = [getattr(momav, n) for n in dir(momav) if not n.startswith("_")]
    assert {"load_airframe", "efficiency", "worst_case", "feasibility", "hover", "Allocator", "InputError"} <= set(dir(momav))
    for obj in public:
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__.strip()) > 20, obj
    for cls in (momav.Airframe, momav.Arm, momav.EfficiencyResult, momav.FeasibilityResult, momav.Allocator):
        for name, member in vars(cls).items():
            if not name.startswith("_"):
                assert member.__doc__ and member.__doc__.strip(), f"{cls.__name__}.{name}"
    doc = momav.efficiency.__doc__
    for word in ("grid", "unidirectional", "max_thrust_N", "mass_kg", "objective", "KeyboardInterrupt", "InputError"):
        assert word in doc
