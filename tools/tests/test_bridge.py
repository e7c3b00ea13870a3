"""The SR-14 / I-5 bridge scene ("Three dimensional extended distinct element method applied
to bridge collapse analysis", the bridge paper): element and spring counts, the member
strengths derived from the paper's capacities, a short run that keeps every element, and the
failure summary."""

import json
from dataclasses import replace

import numpy as np
import pytest

from edemgen import lammps_input as w
from edemgen import lammps_run
from edemgen.analysis import members
from edemgen.analysis.viewer import ELEMENT_COLUMNS
from edemgen.edem_outputs import FAILURE_VALUES
from edemgen.errors import ParameterError
from edemgen.scenes import bridge


def test_default_resolution_is_close_to_the_papers_5578_spheres():
    geometry = bridge.Geometry(bridge.Bridge())
    assert abs(len(geometry.points) - 5578) < 0.01 * 5578
    assert len(np.unique(np.round(geometry.points, 6), axis=0)) == len(geometry.points)    # no two alike
    counts = {k: int((geometry.kind == k).sum()) for k in set(geometry.kind)}
    assert counts["pier2"] + counts["base"] // 2 == 2 * 3 * 9      # 2 x 3 columns, 9.00 m
    assert counts["deck"] == geometry.ncol * 17 * 2                # 16.8 m x 2.15 m at d = 1 m


def test_springs_by_member():
    geometry = bridge.Geometry(bridge.Bridge())
    pairs, spring_members = geometry.springs()
    count = np.bincount(spring_members, minlength=len(bridge.MEMBERS))
    assert count[bridge.MEMBERS.index("restrainers")] == 17 * 2    # every deck-end element to the hinge
    for pier in ("pier2", "pier3"):                                # column heads into the deck
        joints = spring_members == bridge.MEMBERS.index(f"{pier} joints")
        assert joints.sum() == 6
        assert ((geometry.kind[pairs[joints]] == pier).sum(axis=1) == 1).all()
    assert (pairs[:, 0] != pairs[:, 1]).all()


@pytest.mark.parametrize("radius, rings", [(0.5, 1), (0.35, 2)])
def test_the_punching_perimeter_is_half_the_decks_depth_from_each_column(radius, rings):
    """The cone around a column: its deck elements and those within half the deck's depth of
    its faces (at r = 0.5 m one ring of 1 m, the depth being 2 m; at r = 0.35 m two of 0.7 m,
    the depth 2.1 m); the perimeter, a member of its own: one spring from each cone element at
    its edge outwards, per layer of the deck."""
    scene = bridge.Bridge(radius=radius)
    geometry = bridge.Geometry(scene)
    pairs, spring_members = geometry.springs()
    along, across = bridge.column_section(scene, geometry.d)
    for pier, x_axis in (("pier2", geometry.x_pier2), ("pier3", geometry.x_pier3)):
        perimeter = spring_members == bridge.MEMBERS.index(f"{pier} punching")
        assert perimeter.sum() == geometry.nz * 2 * (along + across + 4 * rings)    # every layer, four sides
        assert (perimeter == geometry.punching_perimeter(pier, pairs)).all()
        rise = np.abs(np.diff(geometry.points[pairs[perimeter], 2], axis=1))
        assert (rise < 0.1 * geometry.d).all()    # within a layer (the deck's grade only)
        # the outer ends of the perimeter's springs: the first elements outside the cone
        outer = np.abs(geometry.points[pairs[perimeter], :2] - (x_axis, 0.0)).max(axis=(0, 1))
        assert outer == pytest.approx(max(along, across) * 0.5 * geometry.d + rings * geometry.d, abs=0.51 * geometry.d)
        types = bridge.bond_types(geometry, pairs, spring_members)[perimeter]
        assert (types == bridge.BOND_TYPES.index(f"{pier} punching") + 1).all()


def test_the_punching_perimeter_takes_its_own_strength_on_the_lattices_section():
    for scene, strength in ((bridge.Bridge(), 3e6), (bridge.Bridge(deck_shear=5e6), 3e6),
                            (bridge.Bridge(punching_shear=7e5), 7e5), (bridge.Bridge(radius=0.35), 3e6)):
        coefficients = bridge.member_coefficients(scene, bridge.Geometry(scene), bridge.bridge_springs(scene))
        for pier in ("pier2", "pier3"):
            assert coefficients[f"{pier} punching"][3] == pytest.approx(strength * (2 * scene.radius) ** 2)
            assert coefficients[f"{pier} punching"][:3] == coefficients["deck"][:3]


def test_restrainers_share_their_capacity():
    scene = bridge.Bridge()
    geometry = bridge.Geometry(scene)
    coefficients = bridge.member_coefficients(scene, geometry, bridge.bridge_springs(scene))
    kn, ks, beta, _, _ = coefficients["restrainers"]
    assert ks == 0.0
    assert 34 * kn * (beta - 1) * 1.1 == pytest.approx(1382.0 * bridge.TONNE_FORCE)


def test_a_short_coarse_run_keeps_every_element(tmp_path):
    summary = bridge.generate(bridge.Bridge(radius=1.0, duration=0.01, shaking=None), tmp_path / "bridge")
    screen = lammps_run.run("in.bridge", tmp_path / "bridge", nprocs=2, log="log.bridge")
    loop = [line for line in screen.splitlines() if line.startswith("Loop time")][-1]
    assert loop.endswith(f"with {summary['elements']} atoms")
    assert "Communication cutoff" not in screen    # the ghosts reach as far as LAMMPS asks for the springs
    report = members.failure_sequence(tmp_path / "bridge", summary["dt"])
    assert sum(entry["springs"] for entry in report.values()) == sum(summary["springs"].values())
    text = bridge.report(tmp_path / "bridge", bridge.Bridge(radius=1.0), summary["dt"], 0.01)
    assert "failure sequence" in text and "peak shear" in text and "forces at failure" in text
    assert "pier 3 at the end: 100 % of its springs intact" in text and ": standing" in text
    # nothing presses on the columns of a bridge at rest (the record is read, the report says 0 t)
    for pier in bridge.PIERS:
        times, force = bridge.debris_force(tmp_path / "bridge", pier, summary["dt"])
        assert len(times) > 0 and np.all(force == 0.0), pier
    assert "the largest force of debris on its column 0 t" in text
    for picture in ("intact-springs.png", "member-forces.png", "elevation.png"):
        assert (tmp_path / "bridge" / picture).stat().st_size > 1000
    # the restrainers are installed on the settled deck: every deck-end element to the hinge
    log = (tmp_path / "bridge" / "log.bridge").read_text()
    assert f"added {summary['springs']['restrainers']} pore springs of type {bridge.RESTRAINER_TYPE}" in log
    script = (tmp_path / "bridge" / "in.bridge").read_text()
    assert "edem/excite sine 3.0" in script and " gravity " in script
    assert "bond_style      edem two-stage yes" in script
    for line in (line for line in script.splitlines() if line.startswith("bond_coeff")):
        member = line.split("#")[-1].strip()
        # cracks slide as the debris do, the cables' excepted; bars only in the columns and joints
        assert ("crack_mu 0.6" in line) == (member != "restrainers")
        assert ("steel_k" in line) == (member.startswith("pier") and "punching" not in member), line


def test_a_perturbed_copy_is_the_same_on_one_and_two_ranks(tmp_path):
    """--perturb moves the free elements before they settle, by an amount LAMMPS seeds with each
    atom's position: the copy's elements start at the same places on any rank count, and
    elsewhere than the defaults'."""
    def first_positions(scene, nprocs):
        folder = tmp_path / f"{scene.seed}-{nprocs}"
        bridge.generate(scene, folder)
        lammps_run.run("in.bridge", folder, nprocs=nprocs, log="log.bridge")
        _, frame = lammps_run.read_dump_by_step(folder / "frames.dump")[0]
        order = np.argsort(frame["id"])
        return np.c_[frame["x"], frame["y"], frame["z"]][order]

    coarse = bridge.Bridge(radius=1.0, duration=0.01, shaking=None, settle_time=0.01)
    copy = replace(coarse, perturb=1e-3, seed=7)
    assert "displace_atoms  free random 0.001 0.001 0.001 7 units box" in bridge_script_of(copy, tmp_path)
    assert "displace_atoms" not in bridge_script_of(coarse, tmp_path)
    one, two = first_positions(copy, 1), first_positions(copy, 2)
    assert np.abs(one - two).max() < 1e-9
    moved = np.abs(one - first_positions(coarse, 2)).max()
    assert moved > 1e-4
    with pytest.raises(ParameterError, match="perturb = -1"):
        replace(coarse, perturb=-1.0).validate()


def test_the_undamaged_bridge_of_the_fems_two_hinge_models(tmp_path):
    """--elastic-model 1 and 2: no spring fails (break no) under a sine that breaks springs of the
    collapse's bridge; 2 leaves the restrainers out (the FEM's free hinge), 1 installs them."""
    shaken = bridge.Bridge(radius=1.0, duration=0.3, shaking=None, settle_time=0.01, amplitude_g=2.0)
    failures = {}
    for model in bridge.ELASTIC_MODELS:
        folder = tmp_path / f"model-{model}"
        summary = bridge.generate(replace(shaken, elastic_model=model), folder)
        lammps_run.run("in.bridge", folder, nprocs=2, log="log.bridge")
        failures[model] = len(lammps_run.read_local_dump(folder / "failures.dump")["id1"])
        script = (folder / "in.bridge").read_text()
        assert ("bond_style      edem break no two-stage yes" in script) == (model != 0)
        assert ("create_pore_springs" in script) == (model != bridge.HINGE_FREE)
        text = bridge.report(folder, replace(shaken, elastic_model=model), summary["dt"], shaken.duration)
        peaks = json.loads((folder / "failure-sequence.json").read_text())["peak_force_t"]
        assert (peaks["restrainers"] > 0) == (model != bridge.HINGE_FREE), model
        assert f"the restrainers' peak tension {peaks['restrainers']:.0f} t" in text and "-0 t" not in text
        # the piers' drift is recorded in the undamaged bridge only
        assert ("fix             drift all ave/time" in script) == (model != 0)
        lateral = json.loads((folder / "failure-sequence.json").read_text())["lateral_response"]
        assert (lateral is None) == (model == 0)
        if lateral:
            # the run ends within the sine's ramp: no stiffness after it, the drifts of the ramp
            assert lateral["stiffness_GN_per_m"]["pier2"] == [None, None] and "pier 2 is - times as stiff" in text
            assert all(0.0 < drift < 0.2e3 for pier in bridge.PIERS for drift in lateral["peak_drift_mm"][pier])
            # over the ramp the shear opposes the drift across the bridge, and the shorter pier 2 is
            # the stiffer (along it, at r = 1 m, a column is a single chain of elements)
            times, drift, _ = bridge.pier_drift(folder, summary["dt"])
            assert lateral["hinge_lift_mm"] >= 0.0
            records = bridge.section_records(folder, summary["dt"])
            _, (pier2, _) = bridge.pier_stiffness(records["pier2"], times, drift["pier2"], 0.0)
            _, (pier3, _) = bridge.pier_stiffness(records["pier3"], times, drift["pier3"], 0.0)
            assert pier2 > pier3 > 0, (pier2, pier3)
    assert failures[0] > 0 and failures[bridge.HINGE_FIXED] == failures[bridge.HINGE_FREE] == 0
    with pytest.raises(ParameterError, match="elastic_model = 3 must be one of 0, 1, 2"):
        replace(shaken, elastic_model=3).validate()


def bridge_script_of(scene, tmp_path):
    folder = tmp_path / f"script-{scene.perturb:g}"
    bridge.generate(scene, folder)
    return (folder / "in.bridge").read_text()


def test_the_ghosts_reach_a_cracked_restrainer_and_a_perturbed_spring(tmp_path):
    """The longest springs are the restrainers create_pore_springs makes (1.188 d at most); a
    cracked one lasts to REMOVE_RATIO times that. A perturbation lengthens the data's springs."""
    def cutoff(scene):
        folder = tmp_path / f"{scene.perturb:g}-{scene.two_stage}"
        bridge.generate(scene, folder)
        script = (folder / "in.bridge").read_text()
        return float(next(line.split()[-1] for line in script.splitlines() if line.startswith("comm_modify")))

    coarse = bridge.Bridge(radius=1.0)
    d = 2.0 * coarse.radius
    restrainer = bridge.RESTRAINER_REACH * (1.0 + bridge.HINGE_GAP) * d
    assert restrainer * w.REMOVE_RATIO + 0.2 * d < cutoff(coarse) <= restrainer * w.REMOVE_RATIO + 0.2 * d + 1e-6
    shaken = replace(coarse, perturb=0.2)
    assert cutoff(shaken) > (d + 2 * 3 ** 0.5 * 0.2) * w.REMOVE_RATIO + 0.2 * d
    assert cutoff(replace(coarse, two_stage=False)) < 1.01 * restrainer + 0.2 * d


def test_pier_sections_are_the_two_layers_at_mid_height():
    geometry = bridge.Geometry(bridge.Bridge())
    for pier, layers in (("pier2", 9), ("pier3", 12)):
        below, above = geometry.pier_section(pier)
        assert len(below) == len(above) == 2 * 3                         # the whole 2 x 3 section
        dz = geometry.points[above - 1, 2] - geometry.points[below - 1, 2]
        assert np.allclose(dz, geometry.d)                               # one layer apart, all columns
        assert (geometry.kind[np.r_[below, above] - 1] == pier).all()
    deck_end, face = geometry.hinge_sides()
    assert len(deck_end) == len(face) == 17 * 2
    gap = geometry.points[face - 1, 0].mean() - geometry.points[deck_end - 1, 0].mean()
    assert gap == pytest.approx((1 + bridge.HINGE_GAP) * geometry.d)


def test_member_forces_sum_the_force_across_each_section(tmp_path):
    """Synthetic section records. Piers: two springs crossing the cut, one listed from below,
    one from above (its elements touching: an element spring's force too), and a spring within
    a layer that must not count. Restrainers: one spring across the hinge in tension, listed
    from each side, and one along the deck's end."""
    folder = tmp_path / "bridge"
    folder.mkdir()
    points = np.array([[0, 0, 0], [0, 0, 1], [1, 0, 0], [1, 0, 1], [2.1, 0, 0], [2.1, 0, 1]], dtype=float)
    members.save(folder / "members.npz", [[1, 2], [3, 4], [1, 3]], [1, 1, 1], bridge.MEMBERS,
                 points=points, spacing=1.0)
    t = bridge.TONNE_FORCE
    rows = {"pier2": [f"1 2 {t} 0 {-4 * t} {t} {2 * t} 0 0 0 0",    # first atom below: the upper one feels the opposite
                      f"4 3 {3 * t} 0 {5 * t} 0 {t} 0 0 0 {t}",      # first atom above, touching
                      f"1 3 {50 * t} 0 0 0 0 0 {9 * t} 0 0"],        # horizontal: no crossing
            "restrainers": [f"3 5 {7 * t} 0 0 0 0 0 0 0 0",          # the deck's end pulled towards the hinge
                            f"6 4 {-5 * t} 0 0 0 0 0 0 0 0",         # the hinge's face pulled towards the deck
                            f"3 4 0 0 {9 * t} 0 0 0 0 0 0"]}         # within the deck's end: no crossing
    rows["pier3"] = rows["pier2"]
    for name, lines in rows.items():
        (folder / f"section_{name}.dump").write_text(
            "ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n3\nITEM: ENTRIES "
            + " ".join(bridge.SECTION_IDS + bridge.SECTION_FORCES) + "\n" + "\n".join(lines) + "\n")
    forces = bridge.member_forces(bridge.section_records(folder, 0.5))
    times, shear = forces["pier2"]
    assert times.tolist() == [5.0]
    # on the upper atoms: -(2, 2, -4) + (3, 1, 6) = (1, -1, 10) tonnes
    assert shear[0] == pytest.approx(np.hypot(1.0, -1.0))
    assert forces["restrainers"][1][0] == pytest.approx(7.0 + 5.0)
    # their moment about the section's centre (0.5, 0, 0.5): (-0.5, 0, 0) x (-2, -2, 4) +
    # (0.5, 0, 0) x (3, 1, 6) = (0, 2, 1) + (0, -3, 0.5)
    record = bridge.section_force(folder, "pier2", 0.5)
    assert record.force[0] == pytest.approx(np.array([1.0, -1.0, 10.0]) * t)
    assert record.moment[0] == pytest.approx(np.array([0.0, -1.0, 1.5]) * t)
    # the pore springs alone: the touching spring's element force (0, 0, 1) left out
    assert record.pore_force[0] == pytest.approx(np.array([1.0, -1.0, 9.0]) * t)
    assert record.pore_moment[0] == pytest.approx(np.array([0.0, -0.5, 1.5]) * t)
    # the pore springs' in-plane forces on the upper atoms, (-2, -2) and (3, 1): the larger over the
    # mean's magnitude, |(3, 1)| / (|(1, -1)| / 2)
    assert record.pore_peak_share[0] == pytest.approx(np.hypot(3, 1) * 2 / np.hypot(1, -1))
    force, moment, pore, _ = record.at(5.0)
    assert force == pytest.approx(record.force[0]) and pore == pytest.approx(record.pore_force[0])


def test_a_piers_stiffness_is_its_shear_over_its_drift(tmp_path):
    """pier_drift reads the tops' record from the settled state; pier_stiffness fits the shear
    that opposes the drift after the ramp (before it, a shear that does not follow the drift)."""
    dt, every = 0.001, 10
    steps = np.arange(0, 2001, every)
    t = steps * dt
    drift = {"pier2": np.c_[0.02 * np.sin(6 * np.pi * t), 0.01 * np.cos(6 * np.pi * t) - 0.01],
             "pier3": np.c_[0.03 * t * np.sin(6 * np.pi * t), 0.05 * np.sin(6 * np.pi * t)]}
    settled = {"pier2": (50.0, 0.1), "pier3": (105.0, -0.2)}
    rise = np.maximum(0.0, 0.1 * np.sin(6 * np.pi * t))    # the deck's end lifting off its seat
    columns = ([steps] + [settled[pier][axis] + drift[pier][:, axis] for pier in bridge.PIERS for axis in (0, 1)]
               + [14.0 + rise])
    np.savetxt(tmp_path / bridge.DRIFT_FILE, np.c_[tuple(columns)], header="TimeStep ...")
    times, read, lift = bridge.pier_drift(tmp_path, dt)
    assert times == pytest.approx(t) and lift == pytest.approx(rise, abs=1e-12)
    for pier in bridge.PIERS:
        assert read[pier] == pytest.approx(drift[pier], abs=1e-12)
    # the shear of a 0.2 GN/m along, 0.5 GN/m across pier, and before 0.5 s a shear that does not follow
    k = np.array([0.2e9, 0.5e9])
    record_times = np.arange(0.0, 2.0, 0.002)
    u = np.c_[tuple(np.interp(record_times, t, drift["pier2"][:, axis]) for axis in (0, 1))]
    # on a shear the pier carries at rest (the settled state's first record)
    at_rest = np.array([3e6, -1e6])
    force = at_rest - k * u
    force[(record_times > 0.0) & (record_times < 0.5)] = 1e7
    record = bridge.SectionRecord(record_times, np.c_[force, np.zeros(len(record_times))], *[None] * 4)
    fits = bridge.pier_stiffness(record, times, read["pier2"], 0.5)
    assert [k for k, _ in fits] == pytest.approx(k, rel=1e-6) and [r2 for _, r2 in fits] == pytest.approx([1.0, 1.0])
    (along, r2), _ = bridge.pier_stiffness(record, times, read["pier2"], 0.0)
    assert abs(along - k[0]) > 0.2 * k[0] and r2 < 0.5, (along, r2)
    assert bridge.pier_stiffness(record, times, read["pier2"], 2.5) == [(None, None), (None, None)]
    # the section's record past the drift's end is left out, not read against the last drift
    longer = bridge.SectionRecord(np.r_[record_times, 2.5], np.r_[record.force, [[9e9, 9e9, 0.0]]], *[None] * 4)
    assert [k for k, _ in bridge.pier_stiffness(longer, times, read["pier2"], 0.5)] == pytest.approx(k, rel=1e-6)


def test_a_column_in_double_curvature_has_equal_and_opposite_end_moments():
    """No moment at mid-height: the shear V's lever arm to each end section (4 m for pier 2's
    nine layers: the base section 8 m below the deck) gives -+ V a about the y axis."""
    geometry = bridge.Geometry(bridge.Bridge())
    assert geometry.pier_end_arms("pier2") == (4.0, 4.0)
    ends = bridge.end_section_loads(geometry, "pier2", np.array([2.0, 0.0, 7.0]), np.zeros(3))
    assert ends["base"] == pytest.approx([0.0, 8.0, 0.0])
    assert ends["top"] == pytest.approx([0.0, -8.0, 0.0])


def test_section_strength_under_double_curvature_is_the_assigned_strength():
    """The scene's cohesion puts the first failure of the section at the assigned shear when it
    bends as flexure_shear_factor assumes (M = V a, a half the free height, along the bridge, the deck's weight on
    it); a shear across the bridge bends the deeper side (3 elements) and fails later, torsion
    sooner."""
    scene = bridge.Bridge()
    geometry = bridge.Geometry(scene)
    for pier, height in (("pier2", 8.0), ("pier3", 11.0)):
        assert bridge.double_curvature_span(geometry, pier) == 0.5 * height
        shear = bridge.assigned_strengths(scene)[pier] * bridge.TONNE_FORCE
        axial = bridge.pier_axial_load(scene, pier)
        along = bridge.section_strength(scene, geometry, pier, np.array([shear, 0.0, axial]),
                                        np.array([0.0, shear * 0.5 * height, 0.0]))
        assert along == pytest.approx(shear)
        across = bridge.section_strength(scene, geometry, pier, np.array([0.0, shear, axial]),
                                         np.array([-shear * 0.5 * height, 0.0, 0.0]))
        assert across > 1.1 * shear
        twisted = bridge.section_strength(scene, geometry, pier, np.array([shear, 0.0, axial]),
                                          np.array([0.0, shear * 0.5 * height, 0.3 * shear]))
        assert twisted < 0.95 * shear


def test_forces_at_failure_read_the_record_at_the_members_failures():
    times = np.array([0.0, 1.0, 2.0, 3.0])
    forces = {"pier2": (times, np.array([0.0, 500.0, 900.0, 100.0]))}
    sequence = {"pier2": {"first_failure_s": 1.5, "lost_10pc_s": 2.0}}
    entry = bridge.forces_at_failure(sequence, forces, bridge.Bridge())["pier2"]
    assert entry == {"assigned_t": 830.0, "at_first_failure_t": pytest.approx(700.0), "largest_before_10pc_t": 900.0}


def test_section_strength_of_a_recorded_oblique_load_is_its_weakest_springs(tmp_path):
    """Round trip: springs across pier 2's mid-height section loaded by an oblique shear,
    bending about both axes and torsion, written as a section record; section_force's force and
    moment, through section_strength, give the shear at which the first spring reaches C + mu Fn
    when the loads grow together (the axial load held), found here spring by spring."""
    scene = bridge.Bridge()
    geometry = bridge.Geometry(scene)
    below, above = geometry.pier_section("pier2")
    folder = tmp_path / "bridge"
    folder.mkdir()
    members.save(folder / "members.npz", np.c_[below, above], [1] * len(below), bridge.MEMBERS,
                 points=geometry.points, spacing=geometry.d)
    middle = 0.5 * (geometry.points[below - 1] + geometry.points[above - 1])
    x, y = (middle[:, :2] - middle[:, :2].mean(axis=0)).T
    n = len(x)
    shear, axial, tilt_x, tilt_y, twist = np.array([3.0e6, -2.0e6]), 8.0e6, 9.0e5, -4.0e5, 6.0e5
    normal = axial / n + tilt_x * x + tilt_y * y                  # on the upper elements, compression up
    tangential = shear / n + twist * np.c_[-y, x]
    rows = [f"{i} {j} 0 0 {fz} {tx} {ty} 0 0 0 0" for i, j, fz, (tx, ty) in zip(above, below, normal, tangential)]
    (folder / "section_pier2.dump").write_text(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ENTRIES\n6\nITEM: ENTRIES "
        + " ".join(bridge.SECTION_IDS + bridge.SECTION_FORCES) + "\n" + "\n".join(rows) + "\n")
    record = bridge.section_force(folder, "pier2", 1.0)
    assert record.pore_force[0] == pytest.approx([*shear, axial])
    _, _, _, cohesion, mu = bridge.member_coefficients(scene, geometry, bridge.bridge_springs(scene))["pier2"]
    bending = tilt_x * x + tilt_y * y
    scale = (cohesion + mu * axial / n) / (np.hypot(*tangential.T) - mu * bending)
    expected = np.hypot(*shear) * scale[scale > 0].min()
    assert bridge.section_strength(scene, geometry, "pier2", record.pore_force[0], record.pore_moment[0]) == \
        pytest.approx(expected)


def test_the_end_where_a_pier_first_failed(tmp_path):
    """From the failure log: a spring into the held base elements, a joint with the deck, or
    elsewhere in the column."""
    kinds = np.array(["base", "pier2", "pier2", "deck", "pier3", "pier3"])
    names = list(bridge.MEMBERS)
    pairs = [[1, 2], [2, 3], [3, 4], [5, 6]]
    springs = [names.index("pier2"), names.index("pier2"), names.index("pier2 joints"), names.index("pier3")]
    for rows, pier2, pier3 in (([(1, 2, 5), (3, 4, 9)], "base", None), ([(3, 4, 5), (1, 2, 9)], "top", None),
                               ([(2, 3, 5), (5, 6, 7)], None, None)):
        folder = tmp_path / f"{pier2}"
        folder.mkdir()
        members.save(folder / "members.npz", pairs, springs, bridge.MEMBERS, kind=kinds)
        lines = [f"{i} {j} {t} 0 0 0 2" for i, j, t in rows]
        (folder / "failures.dump").write_text(
            f"ITEM: TIMESTEP\n10\nITEM: NUMBER OF ENTRIES\n{len(lines)}\nITEM: ENTRIES "
            + " ".join(FAILURE_VALUES) + "\n" + "\n".join(lines) + "\n")
        assert bridge.first_failed_end(folder, "pier2") == pier2
        assert bridge.first_failed_end(folder, "pier3") == pier3


def test_pier_strength_carries_the_bending_of_double_curvature():
    """The section's tension-face spring reaches C + mu Fn (eq. 6) at the assigned shear: V / n =
    C + mu (N / n - V a c / sum x^2), a half the column's free height (above its held base
    layer: 8 m of pier 2's 9, 11 m of pier 3's 12 layers)."""
    scene = bridge.Bridge()
    geometry = bridge.Geometry(scene)
    springs = bridge.bridge_springs(scene)
    coefficients = bridge.member_coefficients(scene, geometry, springs)
    for pier, height in (("pier2", 8.0), ("pier3", 11.0)):
        _, _, _, cohesion, mu = coefficients[pier]
        shear = bridge.assigned_strengths(scene)[pier] * bridge.TONNE_FORCE
        axial = bridge.pier_axial_load(scene, pier)
        bending_on_face = shear * 0.5 * height * 0.5 / (6 * 0.25)    # 2 x 3 springs at x = +-0.5 m
        assert shear / 6 == pytest.approx(cohesion + mu * (axial / 6 - bending_on_face))
        assert coefficients[f"{pier} joints"] == coefficients[pier]      # the column's top section


def test_the_deck_weighs_what_the_box_weighs():
    scene = bridge.Bridge()
    geometry = bridge.Geometry(scene)
    springs = bridge.bridge_springs(scene)
    deck = geometry.kind == "deck"
    mass_per_m = (springs.mass * geometry.densities()[deck] / scene.rho).sum() / (geometry.ncol * geometry.d)
    assert mass_per_m == pytest.approx(scene.rho * scene.deck_area)
    assert (geometry.densities()[~deck] == scene.rho).all()


def test_the_columns_bars_are_the_papers():
    """40 #18 bars over the 2 x 3 vertical springs of a section; #4 hoops at 0.30 m: two legs
    per hoop across a plane, shared by the 3 (across x) or 2 (across y) springs in a layer."""
    scene = bridge.Bridge()
    bars = bridge.member_bars(scene, bridge.Geometry(scene))
    vertical = 40 * 2.581e-3 / 6
    assert float(bars["pier2"]["steel_k"]) == pytest.approx(200e9 * vertical, rel=1e-5)
    assert float(bars["pier3 joints"]["steel_yield"]) == pytest.approx(414e6 * vertical, rel=1e-5)
    hoops = 2 * 1.29e-4 / 0.30 * 0.5 * (1 / 3 + 1 / 2)
    assert float(bars["pier2 horizontal"]["steel_k"]) == pytest.approx(200e9 * hoops, rel=1e-5)
    assert set(bars) == {"pier2", "pier3", "pier2 joints", "pier3 joints", "pier2 horizontal", "pier3 horizontal"}


def synthetic_run(folder, final):
    """members.npz of a 2-layer pier (layer 0 on top) and a 4-element deck span, and a view
    dump whose last step puts the elements at `final` (N x 3)."""
    folder.mkdir()
    kind = np.array(["pier3", "pier3", "pier3", "pier3", "deck", "deck", "deck", "deck"])
    points = np.array([[10, 0, 2.05], [11, 0, 2.0], [10, 0, 1], [11, 0, 1],
                       [0, 0, 5], [1, 0, 5], [2, 0, 5], [3, 0, 5]], dtype=float)
    layer = np.array([0, 0, 1, 1, -1, -1, -1, -1])
    members.save(folder / "members.npz", [[1, 3]], [2], bridge.MEMBERS, kind=kind, points=points, layer=layer,
                 spacing=1.0)
    header = "ITEM: TIMESTEP\n{}\nITEM: NUMBER OF ATOMS\n8\nITEM: ATOMS " + " ".join(ELEMENT_COLUMNS) + "\n"
    rows = lambda xyz: "".join(f"{i + 1} 1 {x} {y} {z} 0.5 4 0\n" for i, (x, y, z) in enumerate(xyz))  # noqa: E731
    (folder / "view.dump").write_text(header.format(0) + rows(points) + header.format(100) + rows(final))


def test_pier3_state_and_the_span_on_the_ground(tmp_path):
    final = np.array([[10, 0, 2.05], [11, 0, 2.0], [10, 0, 1], [11, 0, 1],
                      [0, 0, 0.5], [1, 0, 0.5], [2, 0, 5], [3, 0, 5]], dtype=float)
    final[:2, 0] += 1.5                                   # both top elements (their z differ) moved 1.5 m
    synthetic_run(tmp_path / "bridge", final)
    assert bridge.pier_top_displacement(tmp_path / "bridge") == pytest.approx(1.5)
    sequence = {"pier3": {"springs": 10, "failed": 2}}
    state = bridge.pier3_state(tmp_path / "bridge", sequence, 1.0)
    assert state == {"intact": pytest.approx(0.8), "top_moved_m": pytest.approx(1.5), "standing": False}
    assert bridge.pier3_state(tmp_path / "bridge", sequence, 2.0)["standing"]
    assert not bridge.pier3_state(tmp_path / "bridge", {"pier3": {"springs": 10, "failed": 6}}, 2.0)["standing"]
    # the span: deck elements short of pier 3's column by two diameters (x < 8), half of them down
    assert bridge.span_on_the_ground(tmp_path / "bridge") == pytest.approx(0.5)


def test_debris_are_every_element_but_the_column_its_footing_and_the_deck_over_it():
    geometry = bridge.Geometry(bridge.Bridge())
    lines = bridge.debris_lines(geometry)

    def ids(group):
        words = next(line.split() for line in lines if line.split()[:2] == ["group", group])
        return set(map(int, words[3:]))

    for pier in bridge.PIERS:
        column, body = ids(f"{pier}_column"), ids(f"{pier}_body")
        footing, cone = set(geometry.ids(geometry.footing(pier))), set(geometry.ids(geometry.punching_cone(pier)))
        assert column == set(geometry.ids(geometry.kind == pier))
        assert body == column | footing | cone
        # the footing: one fixed element right under each line of the column's elements
        points = geometry.points
        lines_of_column = {tuple(points[i - 1, :2]) for i in column}
        assert len(footing) == len(lines_of_column)
        for i in footing:
            above = [j for j in column if np.allclose(points[j - 1, :2], points[i - 1, :2])]
            assert geometry.kind[i - 1] == "base"
            assert min(points[j - 1, 2] for j in above) == pytest.approx(points[i - 1, 2] + geometry.d)
        # the cone: the deck elements cut off by the punching perimeter
        assert cone and all(geometry.kind[i - 1] == "deck" for i in cone)
        assert f"compute         debris_{pier} {pier}_column group/group {pier}_debris" in lines


def test_the_debris_force_at_a_piers_failure_and_after_it():
    record = (np.array([0.0, 1.0, 2.0, 2.05, 2.2, 3.0]), np.array([0.0, 5.0, 100.0, 3000.0, 4000.0, 50.0]))
    entry = bridge.debris_at_failure(record, 2.01)
    # the last record up to the failure, and the largest within DEBRIS_WINDOW (0.1 s) after it
    assert entry == {"debris_t": 100.0, "largest_debris_after_t": 3000.0}
    assert bridge.largest_debris_force(record) == (4000.0, 2.2)
    assert bridge.largest_debris_force(record, 3.5) == (0.0, None)
    assert "with 100 t then, 3000 t at most in the 0.1 s after" in bridge.debris_clause(entry)


@pytest.mark.parametrize("kwargs, message", [
    (dict(pier2_height=13.0), "pier 2"), (dict(radius=-1), "radius"), (dict(deck_area=0.0), "deck_area"),
    (dict(hoop_spacing=0.0), "hoop_spacing"), (dict(column_bars=-1), "column_bars"),
    (dict(shaking=13.0), "at most the duration"), (dict(shaking=4.1), "half periods"),
    (dict(punching_shear=0.0), "punching_shear"), (dict(shaken_axes=""), "shaken_axes"),
    (dict(shaken_axes="xw"), "shaken_axes = 'xw' must name each of x, y, z"), (dict(shaken_axes="xx"), "at most once")])
def test_bad_parameters(kwargs, message):
    with pytest.raises(ParameterError, match=message):
        bridge.Bridge(**kwargs).validate()


def test_the_shaking_may_stop_at_any_half_period_or_last_the_run():
    bridge.Bridge(shaking=4.5).validate()                 # 27 half periods of 3 Hz
    bridge.Bridge(shaking=None).validate()


def test_the_sine_shakes_the_axes_named(tmp_path):
    """--shaken-axes: fix edem/excite's amplitude on the named axes, NULL on the others."""
    scene = bridge.Bridge(radius=1.0, duration=0.1, shaking=None, settle_time=0.01, amplitude_g=0.5)
    for axes, amplitudes in (("xyz", "4.90332 4.90332 4.90332"), ("x", "4.90332 NULL NULL"), ("zx", "4.90332 NULL 4.90332")):
        folder = tmp_path / axes
        bridge.generate(replace(scene, shaken_axes=axes), folder)
        assert f"edem/excite sine 3.0 {amplitudes} ramp" in (folder / "in.bridge").read_text()
