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
