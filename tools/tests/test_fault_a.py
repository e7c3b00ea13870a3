"""Fault Model A ("Study of fracture process of an earthquake fault"): log-normal radii, the
packing under pressure, and a short displacement-controlled shear that keeps every disk and accounts for every spring."""
import numpy as np
import pytest
from scipy.spatial import cKDTree

from edemgen.errors import ParameterError
from edemgen import lammps_run
from edemgen.scenes import fault_a


def test_radii_are_log_normal_with_the_given_median_and_spread():
    scene = fault_a.FaultA()
    r = fault_a.radii(scene)
    assert len(r) == 1800
    assert np.median(r) == pytest.approx(scene.radius, rel=0.05)
    assert np.std(np.log(r)) == pytest.approx(scene.sigma, rel=0.1)


def test_loose_start_has_no_overlaps():
    r = fault_a.radii(fault_a.FaultA())
    points, _ = fault_a.loose_packing(r, 2.0)
    spacing = np.min(np.diff(np.unique(points[:, 0])))
    assert spacing > 2 * r.max()


def test_bad_parameters():
    with pytest.raises(ParameterError, match="sigma"):
        fault_a.FaultA(sigma=1.5).validate()
    with pytest.raises(ParameterError, match="pressure"):
        fault_a.FaultA(pressure=-1).validate()
    with pytest.raises(ParameterError, match="band = 1.5"):
        fault_a.FaultA(band=1.5).validate()
    with pytest.raises(ParameterError, match="band_cohesion"):
        fault_a.FaultA(band_cohesion=0).validate()
    with pytest.raises(ParameterError, match="band is weaker"):
        fault_a.FaultA(band_cohesion=1.5).validate()
    with pytest.raises(ParameterError, match="packing_friction"):
        fault_a.FaultA(packing_friction=-0.1).validate()


def test_weak_band_springs_get_their_own_type(tmp_path):
    """The springs between disks of the middle fifth get the band's bond type and cohesion."""
    scene = fault_a.FaultA(band=0.2, band_cohesion=0.25, shear_strain=0.0004)
    fault_a.generate(scene, tmp_path / "a")
    script = (tmp_path / "a" / "in.packing").read_text()
    assert f"set             group weak_band bond {fault_a.BAND_TYPE}" in script
    assert f" {scene.cohesion * 0.25!r} " in script
    log = (tmp_path / "a" / "log.packing").read_text()
    settings = int(log.split(" settings made for bond")[0].split()[-1])
    springs = int(log.split("added ")[1].split()[0])
    # a fifth of the height holds about a fifth of the springs, each counted on its two atoms
    assert 0.25 * springs < settings < 0.6 * springs


def test_without_the_band_every_spring_is_of_the_rock(tmp_path):
    """band 0: no weak band region, one bond type's cohesion."""
    fault_a.generate(fault_a.FaultA(band=0.0, shear_strain=0.0004), tmp_path / "a")
    script = (tmp_path / "a" / "in.packing").read_text()
    assert "weak_band" not in script
    log = (tmp_path / "a" / "log.packing").read_text()
    assert " settings made for bond" not in log


def test_packed_and_sheared_model_keeps_every_disk_and_spring(tmp_path):
    summary = fault_a.generate(fault_a.FaultA(shear_strain=0.0004), tmp_path / "a")
    packing_log = (tmp_path / "a" / "log.packing").read_text()
    springs = int(packing_log.split("added ")[1].split()[0])
    assert springs > 1.5 * 1800    # a dense packing: most disks touch 3 or more others
    history = fault_a.run_shear(tmp_path / "a", nprocs=2)
    log = (tmp_path / "a" / "log.shear").read_text().splitlines()
    assert [line for line in log if line.startswith("Loop time")][-1].endswith("with 1800 atoms")
    total = history["intact"] + history["tension"] + history["shear"]
    assert np.all(total == springs)
    assert history["friction_force"][-1] > 0    # the sample resists the shear
    # the top side has moved shear_strain times the height (the shear ends within the speed's
    # ramp here), as fix move took it and as the thermo's shear displacement says
    height = fault_a.packed_height(packing_log)
    frames = lammps_run.read_dump_by_step(tmp_path / "a" / "view.dump")
    first, last = (dict(zip(f["id"], f["x"])) for _, f in (frames[0], frames[-1]))
    top = frames[0][1]["id"][frames[0][1]["y"] > frames[0][1]["y"].max() - fault_a.SIDE_LAYER * 2 * 2.5]
    width = frames[0][1]["x"].max() - frames[0][1]["x"].min()
    moved = np.array([(last[i] - first[i] + 0.5 * width) % width - 0.5 * width for i in top])
    assert fault_a.shear_duration(fault_a.FaultA(shear_strain=0.0004)) < fault_a.ramp_time(fault_a.FaultA())
    assert np.median(moved) == pytest.approx(0.0004 * height, rel=0.01)
    assert history["shear_displacement"][-1] == pytest.approx(0.0004 * height, rel=0.01)
    fault_a.plot_report(tmp_path / "a")
    assert (tmp_path / "a" / "dilatancy-friction.png").stat().st_size > 1000
    assert (tmp_path / "a" / "crack-map.png").stat().st_size > 1000
    assert summary["elements"] == 1800
    # the drawn test's candidates: every spring's midpoint but those across the periodic x wrap
    midpoints = fault_a.spring_midpoints(tmp_path / "a")
    assert 0.95 * springs < len(midpoints) < springs
    nearest, _ = cKDTree(np.c_[frames[0][1]["x"], frames[0][1]["y"]]).query(midpoints, k=2)
    assert nearest.max() < 2 * 2.5 * 2.0    # each midpoint between its two disks, not half a box away


@pytest.mark.parametrize("shear_strain, within_the_ramp", [(0.04, False), (0.0001, True)])
def test_the_shear_runs_until_the_top_side_has_moved_shear_strain_times_the_height(shear_strain, within_the_ramp):
    scene = fault_a.FaultA(shear_strain=shear_strain)
    ramp, duration = fault_a.ramp_time(scene), fault_a.shear_duration(scene)
    t = np.linspace(0.0, duration, 200001)
    speed_over_height = scene.shear_rate * np.minimum(t / ramp, 1.0)    # the input's v_speed / v_height
    moved = np.sum(0.5 * (speed_over_height[1:] + speed_over_height[:-1]) * np.diff(t))
    assert moved == pytest.approx(shear_strain, rel=1e-6)
    assert (duration < ramp) == within_the_ramp


def test_the_cracks_up_to_the_first_slip_are_those_logged_by_its_step():
    """The first slip is the thermo row where the friction force first drops by a tenth of its
    largest value; the failures logged up to its step are judged, in a line at 30 degrees, the
    later ones elsewhere not."""
    history = {"friction_force": np.array([0.0, 5.0, 9.5, 8.0, 10.0, 9.6]),
               "step": np.array([0, 10, 20, 30, 40, 50])}
    along = np.arange(3) * 4.0
    log = {"time": np.array([5, 15, 20, 25, 45]),
           "x": np.r_[along * np.cos(np.pi / 6), 100.0, 103.0], "y": np.r_[along * np.sin(np.pi / 6), 0.0, 3.0]}
    row, formed, found = fault_a.chains_to_first_slip(fault_a.FaultA(), history, log)
    assert row == 2
    assert formed.tolist() == [True, True, True, False, False]
    assert found["mean"] == pytest.approx(30.0) and found["failures"] == 3
    # without a slip the failures of the whole run are judged, and the text says there was none
    history.update(friction_force=np.array([0.0, 5.0, 9.5, 9.6, 10.0, 10.0]),
                   shear_displacement=np.linspace(0.0, 1.0, 6))
    row, formed, _ = fault_a.chains_to_first_slip(fault_a.FaultA(), history, log)
    assert row is None and formed.all()
    assert fault_a.slip_text(history, row) == "none by the end of the run"
    assert fault_a.slip_text(history, 2) == "at shear displacement 0.40 m, the friction force 95% of its largest"
