"""edemgen calibrate: the fitted springs hit their targets in the virtual tests, in few runs."""
import pytest

from edemgen.checks import calibration
from edemgen.errors import ParameterError


@pytest.mark.parametrize("lattice", ["hex", "sc"])
def test_calibration_hits_its_targets(lattice, tmp_path):
    targets = calibration.Targets(lattice=lattice, tension=2.0e6, shear=5.0e6)
    result = calibration.calibrate(targets, tmp_path, nprocs=2)
    assert result["wave_speed"] == pytest.approx(result["vp"], rel=0.002)
    assert result["tensile_strength"] == pytest.approx(2.0e6, rel=0.01)
    assert result["shear_strength"] == pytest.approx(5.0e6, rel=0.02)
    assert all(1 <= runs <= 3 for runs in result["runs"].values())
    # the hexagonal lattice is stiffer than the chain formula (P waves at 1.125 Vp), so its
    # springs are scaled down by about 1 / 1.125^2; the cubic one barely moves
    expected_scale = {"hex": 1 / 1.125 ** 2, "sc": 1.0}[lattice]
    assert result["stiffness_scale"] == pytest.approx(expected_scale, rel=0.03)


def test_bad_targets():
    with pytest.raises(ParameterError, match="lattice"):
        calibration.Targets(lattice="bcc").validate()
    with pytest.raises(ParameterError, match="tension"):
        calibration.Targets(tension=-1).validate()


def test_compression_fit_hits_its_target_through_the_springs_compressive_strength(tmp_path):
    targets = calibration.Targets(lattice="hex", tension=3.0e6, shear=6.0e6, compression=1.2e7)
    result = calibration.calibrate(targets, tmp_path, nprocs=2)
    assert result["compressive_strength"] == pytest.approx(1.2e7, rel=0.02)
    assert 1 <= result["runs"]["compression"] <= 4
    # the block's strength follows crush: half the springs' strength, about half the block's
    springs = calibration.scaled_springs(targets, result["stiffness_scale"])
    half = calibration.strength_test(targets, springs, "compression", result["beta"], result["cohesion"],
                                     tmp_path / "half", 2, crush=0.5 * result["crush"])
    assert half == pytest.approx(0.5 * result["compressive_strength"], rel=0.05)


def test_a_compressive_strength_above_the_mohr_coulomb_limit_is_an_error(tmp_path):
    # C = 6 MPa and mu = 0.5 bound the uniaxial compressive strength of a Mohr-Coulomb material
    # to 2 C cos(phi) / (1 - sin(phi)) = 19 MPa: 30 MPa cannot be reached by crushing
    targets = calibration.Targets(lattice="hex", tension=3.0e6, shear=6.0e6, compression=3.0e7)
    springs = calibration.scaled_springs(targets, 0.80809)
    counter = iter(range(100))
    with pytest.raises(ParameterError, match="failed by shear or tension at .* before any was crushed"):
        calibration.fit_compression(targets, springs, 1.0003007, 2.85568e6, lambda: tmp_path / f"c{next(counter)}", 2)
    with pytest.raises(ParameterError, match="compression"):
        calibration.Targets(compression=1.0e6).validate()
