"""The 2D frames of "Simulation of concrete frame collapse due to dynamic loading" (the frame
paper) and "Simulation of collapse of structures due to earthquakes using the extended
distinct element method", the concrete specimen of the frame paper's Case 1, and the linear
modes the frames' input frequency comes from."""
import json
import math
import os
import subprocess

import numpy as np
import pytest

from edemgen import lammps_input, lammps_run
from edemgen.analysis import collapse_modes, modes, pictures, rocking, viewer
from edemgen.errors import ParameterError
from edemgen.scenes import beam, frames


def test_two_disk_modes_match_the_closed_forms():
    """A free disk bonded to a fixed one, side by side (gravity does not load the spring):
    axial omega^2 = kn / m; shear and rotation coupled through the lever arm l = d / 2:
    omega^2 = ks (1 / m + l^2 / I), I = m r^2 / 2; and the free rolling about the contact
    point, omega = 0 (a pore spring has no bending stiffness)."""
    r, m, kn, ks = 0.5, 3.0, 1.0e6, 4.0e5
    points = np.array([[0.0, 0.0, 0.0], [2 * r, 0.0, 0.0]])
    structure = modes.Structure(points, np.array([[0, 1]]), kn, ks, 7.0e5, 2.0e5, [m, m], r,
                                np.array([True, False]))
    omega = np.sort(np.sqrt(np.abs(np.linalg.eigvalsh(
        (structure.k.toarray() / np.sqrt(structure.m)[:, None]) / np.sqrt(structure.m)[None, :]))))
    expected = [0.0, math.sqrt(kn / m), math.sqrt(ks * (1 / m + r ** 2 / (0.5 * m * r ** 2)))]
    assert omega == pytest.approx(sorted(expected), abs=1e-6 * max(expected))
    assert not structure.compressed.any()


def test_3d_pair_modes_and_rigid_rotation():
    """Spheres: with one held, omega^2 = kn / m (normal), ks (1 / m + r^2 / I) twice (shear with
    rotation, I = 2/5 m r^2) and three zeros (rolling twice, twisting); a rigid rotation of a
    free pair stores no energy."""
    r, m, kn, ks = 0.5, 3.0, 1.0e6, 4.0e5
    points = np.array([[0.0, 0.0, 0.0], [2 * r, 0.0, 0.0]])
    held = modes.Structure(points, np.array([[0, 1]]), kn, ks, 0.0, 0.0, [m, m], r,
                           np.array([True, False]), dim=3)
    a = (held.k.toarray() / np.sqrt(held.m)[:, None]) / np.sqrt(held.m)[None, :]
    omega2 = np.sort(np.linalg.eigvalsh(a))
    shear = ks * (1 / m + r ** 2 / (0.4 * m * r ** 2))
    assert omega2 == pytest.approx(sorted([0, 0, 0, shear, shear, kn / m]), abs=1e-6 * kn / m)
    k = modes.stiffness(points, np.array([[0, 1]]), kn, ks, dim=3).toarray()
    w = np.array([0.3, -0.7, 0.5])                         # rotation about the pair's midpoint
    centre = points.mean(axis=0)
    rigid = np.concatenate([np.r_[np.cross(w, x - centre), w] for x in points])
    assert rigid @ k @ rigid == pytest.approx(0.0, abs=1e-9 * kn)


def test_gravity_compression_engages_the_element_spring():
    """A disk standing on a fixed one: the static deflection compresses the pair, so the
    vertical frequency is that of kn + kn_element."""
    r, m, kn, kn_e = 0.5, 2.0, 1.0e6, 3.0e6
    points = np.array([[0.0, 0.0, 0.0], [0.0, 2 * r, 0.0]])
    structure = modes.Structure(points, np.array([[0, 1]]), kn, 0.0, kn_e, 0.0, [m, m], r,
                                np.array([True, False]))
    assert structure.compressed.all()
    assert structure.highest_frequency() == pytest.approx(math.sqrt((kn + kn_e) / m) / (2 * math.pi))


@pytest.mark.parametrize("kind", sorted(frames.KINDS))
@pytest.mark.parametrize("element, across", [(0.4, 2), (0.2, 4)])
def test_frame_layouts(kind, element, across):
    frame = frames.Frame(kind=kind, element=element, across=across)
    geometry = frames.FrameGeometry(frame)
    layout = frame.layout()
    n_stories, bays = layout["stories"], layout["bays"]
    width = bays * geometry.bay_cells + across
    column_rows = sum(rows - across for rows in geometry.rows)
    # footing row, `across` elements across every column line, `across` rows of floor per story
    assert len(geometry.points) == (width + 2) + (bays + 1) * across * column_rows + n_stories * across * width
    assert (geometry.types == frames.GROUND).sum() == width + 2
    pairs, member = geometry.springs()
    names = geometry.member_names()
    assert len(pairs) == len(set(map(tuple, pairs)))
    assert ("hinges" in names) == (kind == "cypress")
    for s in range(n_stories):
        assert (member == names.index(f"story {s + 1} columns")).sum() > 0


@pytest.mark.parametrize("element, across", [(0.4, 2), (0.2, 4)])
def test_the_cypress_hinges_are_the_feet_of_the_upper_columns(element, across):
    """The hinges are the upper columns' springs within a section's depth of the lower deck (the
    pedestals) and their joints with it: per column, `across` joints, and the square of
    `across` x `across` elements joined inside, 2 across (across - 1) springs."""
    frame = frames.Frame(kind="cypress", element=element, across=across)
    geometry = frames.FrameGeometry(frame)
    pairs, member = geometry.springs()
    hinges = pairs[member == geometry.member_names().index("hinges")]
    assert len(hinges) == 2 * (across + 2 * across * (across - 1))
    deck = geometry.points[(geometry.kind == "floor") & (geometry.story == 0), 1].max()
    heights = geometry.points[hinges][:, :, 1]
    assert heights.min() == pytest.approx(deck) and heights.max() == pytest.approx(deck + frame.section())
    feet = geometry.points[geometry.column_foot]
    assert (geometry.story[geometry.column_foot] == 1).all() and len(feet) == 2 * across * across


def test_a_deck_down_on_the_one_below_is_told_from_one_racked_or_fallen_beside_it():
    """The vertical clear-height ratio and whether a floor is over the level below, on the
    Cypress frame's elements: its upper part moved down by the upper story's clear height, then
    sideways as well, then off the lower deck's end and below it."""
    geometry = frames.FrameGeometry(frames.Frame(kind="cypress"))
    points = geometry.points[:, :2]
    levels = frames.level_masks(geometry.story, geometry.kind)
    clear = frames.clear_heights(points, levels)
    upper = geometry.story == 1                   # the upper columns and the upper deck
    distance = frames.clear_height_ratios(points, levels)
    vertical = frames.clear_height_ratios(points, levels, vertical=True)

    def moved(dx, dy):
        now = points + np.where(upper[:, None], [dx, dy], 0.0)
        centres = frames.level_centres(now, levels)
        return distance(centres)[1], vertical(centres)[1], frames.floors_over_level_below(now, levels)[1]

    assert moved(0.0, 0.0) == pytest.approx((1.0, 1.0, True))
    assert moved(0.0, -clear[1]) == pytest.approx((0.0, 0.0, True), abs=1e-12)
    racked = moved(3.0, -clear[1])                 # down and sideways: the distance reads it taller
    assert racked[1] == pytest.approx(0.0, abs=1e-12) and racked[0] > 0.4 and racked[2]
    assert not moved(20.0, -clear[1])[2]           # beside the lower deck
    below = moved(0.0, -clear[1] - 3.0)            # under the lower deck's centroid
    assert below[1] < 0 and not below[2]


def section_cut(frame, height):
    """What crosses a horizontal cut through the frame's columns at `height` above the footing's
    top: the springs' summed shear strength, steel yield force, and the bars' yield moment about
    each column's axis, per column line."""
    geometry = frames.FrameGeometry(frame)
    pairs, member = geometry.springs()
    types, table = frames.member_table(frame, geometry, frames.frame_springs(frame), pairs, member)
    points = geometry.points - [0.0, 0.5 * frame.element, 0.0]
    a, b = points[pairs[:, 0]], points[pairs[:, 1]]
    cut = (np.minimum(a[:, 1], b[:, 1]) < height) & (np.maximum(a[:, 1], b[:, 1]) > height)
    line = np.floor((a[cut, 0] + 0.5 * frame.element) / geometry.layout["bay"] + 1e-9).astype(int)
    axis = line * geometry.layout["bay"] + 0.5 * (frame.section() - frame.element)
    pores = [table[t - 1][1] for t in types[cut]]
    shear = np.array([pore.cohesion for pore in pores], dtype=float)
    steel = np.array([float(pore.steel_yield or 0.0) for pore in pores])
    return ({n: shear[line == n].sum() for n in set(line)}, {n: steel[line == n].sum() for n in set(line)},
            {n: (steel * np.abs(a[cut, 0] - axis))[line == n].sum() for n in set(line)})


@pytest.mark.parametrize("kind", sorted(frames.KINDS))
def test_a_finer_frame_has_the_same_sections_masses_and_strengths(kind):
    """--element 0.2 --across 4 refines the default frame: the same outline and mass, and a cut
    through a column meets the same shear strength, steel and steel yield moment."""
    coarse, fine = frames.Frame(kind=kind), frames.Frame(kind=kind, element=0.2, across=4)
    assert coarse.section() == pytest.approx(fine.section())
    outlines = []
    for frame in (coarse, fine):
        geometry = frames.FrameGeometry(frame)
        standing = geometry.types != frames.GROUND
        r = 0.5 * frame.element
        points = geometry.points[standing] - [-r, r, 0.0]         # the first column's face at x = 0
        outlines.append((points[:, 0].min() - r, points[:, 0].max() + r, points[:, 1].min() - r,
                         points[:, 1].max() + r, frames.frame_mass(geometry, frames.frame_springs(frame))[standing].sum()))
    assert outlines[1] == pytest.approx(outlines[0], rel=1e-9, abs=1e-9)
    height = 1.45       # in the first story, between the rows of both grids
    for quantity_coarse, quantity_fine in zip(section_cut(coarse, height), section_cut(fine, height)):
        assert sorted(quantity_coarse) == sorted(quantity_fine) == list(range(coarse.layout()["bays"] + 1))
        for line in quantity_coarse:
            assert quantity_fine[line] == pytest.approx(quantity_coarse[line], rel=1e-6)


def test_member_strengths_follow_the_kind():
    frame = frames.Frame(kind="pancake")
    geometry = frames.FrameGeometry(frame)
    pairs, member = geometry.springs()
    _, table = frames.member_table(frame, geometry, frames.frame_springs(frame), pairs, member)
    cohesion = {name: pore.cohesion for name, pore in table}
    column = [cohesion[f"story {s} columns"] for s in range(1, 6)]
    assert column == sorted(column, reverse=True) and column[0] > column[-1]     # weaker upwards
    tumbling = frames.Frame(kind="tumbling")
    geometry = frames.FrameGeometry(tumbling)
    pairs, member = geometry.springs()
    types, table = frames.member_table(tumbling, geometry, frames.frame_springs(tumbling), pairs, member)
    assert table[-1][0] == "weak column line" and (types == len(table)).sum() > 0
    cohesion = {name: pore.cohesion for name, pore in table}
    braced = frames.UPPER_PART_BRACING
    # the part above the weak story 4 braced: its floor (floor 4) and everything higher
    assert cohesion["floor 4"] == pytest.approx(braced * cohesion["floor 3"])
    assert cohesion["story 5 columns"] == pytest.approx(braced * cohesion["story 4 columns"])
    soft = frames.FrameGeometry(frames.Frame(kind="soft-story"))
    assert soft.rows[0] > soft.rows[1]
    assert soft.strength_factors()["floor 1"] == braced and soft.strength_factors()["story 2 columns"] == braced


@pytest.mark.skipif("OPENMP" not in lammps_run.installed_packages(), reason="this LAMMPS is built without OPENMP")
def test_run_sh_runs_a_scene_on_threads(tmp_path):
    """A generated scene's run.sh with THREADS runs its input on bond_style edem/omp and
    pair_style edem/omp (LAMMPS's -sf omp -pk omp)."""
    frames.generate(frames.Frame(kind="cypress", duration=0.02, settle_time=0.01), tmp_path / "f")
    env = {**os.environ, "LMP": str(lammps_run.lmp_path()), "NP": "1", "THREADS": "2",
           "MPIRUN": "mpirun --allow-run-as-root --oversubscribe --bind-to none"}
    done = subprocess.run(["sh", "run.sh"], cwd=tmp_path / "f", env=env, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL)
    assert done.returncode == 0, done.stdout[-2000:] + done.stderr[-2000:]
    assert "set 2 OpenMP thread(s) per MPI task" in done.stdout
    assert "Last active /omp style is bond_style edem/omp" in done.stdout
    assert "(1) pair edem/omp, perpetual" in done.stdout


def test_a_short_frame_run_keeps_every_element(tmp_path):
    frame = frames.Frame(kind="pancake", duration=0.02, settle_time=0.01)
    summary = frames.generate(frame, tmp_path / "f")
    assert 0.5 < summary["first_sway_hz"] < 5.0 and summary["sine_hz"] == summary["first_sway_hz"]
    assert summary["dt"] < summary["dt_limit_2_over_omega_max"]
    screen = lammps_run.run("in.frame", tmp_path / "f", nprocs=2, log="log.frame")
    loop = [line for line in screen.splitlines() if line.startswith("Loop time")][-1]
    assert loop.endswith(f"with {summary['elements']} atoms")
    assert "Communication cutoff" not in screen    # the ghosts reach as far as LAMMPS asks for the springs
    text = frames.report(tmp_path / "f", summary, frame.layout())
    assert "collapse mode of the collapse paper (pancake): does not match" in text and "warning" not in text
    assert "stories crushed: none" in text
    footing = (frames.FrameGeometry(frames.Frame()).types == frames.GROUND).sum()
    assert f"fragments held by intact springs at the end: 1 from {summary['elements'] - footing} elements" in text
    steps = [step for step, _ in pictures.snapshot_images(tmp_path / "f")]
    assert steps[0] == 0 and steps == sorted(steps) and len(steps) == 13
    pictures.contact_sheet(tmp_path / "f", summary["dt"], tmp_path / "f" / "snapshots.png", "pancake")
    assert (tmp_path / "f" / "snapshots.png").stat().st_size > 10000
    pictures.movie(tmp_path / "f", tmp_path / "f" / "movie.gif", summary["dt"])
    from PIL import Image
    with Image.open(tmp_path / "f" / "movie.gif") as gif:
        assert gif.n_frames == 13
    # the output other tools read: the elements and the springs at the same steps, as VTK too
    elements = lammps_run.read_dump_by_step(tmp_path / "f" / viewer.ELEMENTS_DUMP)
    springs = dict(lammps_run.read_dump_by_step(tmp_path / "f" / viewer.SPRINGS_DUMP))
    assert len(elements) >= 24 and set(springs) == {step for step, _ in elements}
    step, last = elements[-1]
    assert tuple(last) == viewer.ELEMENT_COLUMNS and len(last["id"]) == summary["elements"]
    assert set(springs[step]["state"]) <= {0.0, 1.0, 2.0, 4.0}
    assert len(springs[step]["atom1"]) == last["intact_springs"].sum() / 2 + last["cracked_springs"].sum() / 2
    vtk = viewer.write_vtk(tmp_path / "f")
    assert len(vtk) == len(elements)
    text = vtk[-1].read_text()
    assert f"POINTS {summary['elements']} double" in text and f"LINES {len(springs[step]['atom1'])} " in text


def test_the_slender_frame_rocks_and_overturns_as_a_body(tmp_path):
    """The slender frame's sine is at its rocking frequency, far below its elastic sway (the
    scene's module says why); under it the frame overturns with its stories intact, as the rigid
    block of its masses does, while that block stands under the same sine at the sway frequency."""
    frame = frames.Frame(kind="slender")
    summary = frames.generate(frame, tmp_path / "f")
    block = rocking.RockingBlock(**summary["rigid_block"])
    assert math.degrees(block.alpha) == pytest.approx(math.degrees(math.atan(2.0 / 21.6)), abs=0.5)
    assert summary["sine_hz"] == pytest.approx(block.frequency_at(frames.ROCKING_AMPLITUDE))
    assert summary["sine_hz"] < summary["first_sway_hz"] / 3
    lammps_run.run("in.frame", tmp_path / "f", nprocs=2, log="log.frame")
    text = frames.report(tmp_path / "f", summary, frame.layout())
    assert "collapse mode of the collapse paper (slender): matches" in text
    rigid = text[text.index("the rigid block"):]
    assert f"at {summary['sine_hz']:.3f} Hz it tilts past 60 deg" in rigid
    assert f"frequency {summary['first_sway_hz']:.3f} Hz it stands" in rigid


def test_the_cypress_upper_deck_comes_down_onto_the_lower_one(tmp_path):
    """At the scene's defaults the hinges break and the upper deck comes to rest on the lower
    one, which stands; unshaken the frame carries its own weight (no hinge fails over the same
    run): the mode is the shaking's, not a frame too weak to stand."""
    for amplitude, name in ((None, "shaken"), (1e-4, "unshaken")):
        frame = frames.Frame(kind="cypress", amplitude_g=amplitude)
        summary = frames.generate(frame, tmp_path / name)
        lammps_run.run("in.frame", tmp_path / name, nprocs=2, log="log.frame")
        frames.report(tmp_path / name, summary, frame.layout())
    collapse = {name: json.loads((tmp_path / name / "collapse.json").read_text()) for name in ("shaken", "unshaken")}
    assert collapse["shaken"]["mode"]["matches"], collapse["shaken"]["mode"]["measured"]
    assert collapse["shaken"]["members"]["story 1 columns"]["failed"] == 0
    assert collapse["unshaken"]["members"]["hinges"]["failed"] == 0


def test_the_sine_ends_at_a_zero_of_its_acceleration_and_the_frame_moves_on_after_it(tmp_path):
    """The sine lasts the kind's shaking rounded to whole half periods, so that the ground stops
    accelerating where the sine is zero, and the run goes on AFTER_SHAKING under gravity."""
    frame = frames.Frame(kind="tumbling")
    summary = frames.generate(frame, tmp_path / "f")
    half_period = 0.5 / summary["sine_hz"]
    halves = summary["shaking_s"] / half_period
    assert halves == pytest.approx(round(halves), abs=1e-9)
    assert abs(summary["shaking_s"] - 6.0) <= 0.5 * half_period
    production = (tmp_path / "f" / "in.frame").read_text().split(lammps_input.PRODUCTION)[1]
    shaken, after = ([int(line.split()[1]) for line in part.splitlines() if line.startswith("run")]
                     for part in production.split(lammps_input.command("unfix", "shake")))
    assert sum(shaken) * summary["dt"] == pytest.approx(summary["shaking_s"], abs=summary["dt"])
    assert (sum(shaken) + sum(after)) * summary["dt"] == pytest.approx(6.0 + frames.AFTER_SHAKING,
                                                                     abs=summary["dt"])
    # a run no longer than the shaking is shaken all of it; a short sine lasts at least its ramp
    assert frames.sine_seconds(frames.Frame(duration=0.6).layout(), 1.0) == 0.6
    assert frames.sine_seconds(frames.Frame(shaking=0.1).layout(), 1.0) == 1.0


def test_the_rigid_blocks_sines_each_end_at_a_zero_of_their_own_acceleration():
    """Housner's block is shaken at the scene's frequency and at the sway frequency, each sine
    rounded to whole half periods of its own (sine_seconds), as fix edem/excite's is."""
    class Recorder:
        def response(self, forcing, duration, overturn):
            return forcing

    layout = frames.Frame(kind="slender").layout()
    sway, scene = 0.83, 0.21
    forcings = frames.rigid_block_response(Recorder(), layout, sway, scene)
    for label, f in (("scene", scene), ("sway", sway)):
        end, amplitude = frames.sine_seconds(layout, f), layout["amplitude_g"] * frames.G
        assert 2 * end * f == pytest.approx(round(2 * end * f), abs=1e-9)
        assert abs(forcings[label](end - 1e-9)) < 1e-6 * amplitude
        assert abs(forcings[label](end - 0.25 / f)) == pytest.approx(amplitude, rel=1e-9)
        assert forcings[label](end + 1e-9) == 0.0


def test_the_modes_are_judged_on_positions_a_tenth_of_a_second_apart(tmp_path):
    """The positions the collapse modes are measured on are POSITIONS_EVERY apart in a default
    run, whatever its length, and 60 times a shorter run."""
    for kind in ("pancake", "slender"):
        summary = frames.generate(frames.Frame(kind=kind), tmp_path / kind)
        every = [int(line.split()[4]) for line in (tmp_path / kind / "in.frame").read_text().splitlines()
                 if line.startswith("dump") and "frames.dump" in line]
        assert every[0] * summary["dt"] == pytest.approx(frames.POSITIONS_EVERY, abs=summary["dt"])
    assert frames.positions_every(600, 1e-3) == 10


def test_beam_specimens(tmp_path):
    plain, reinforced = beam.Beam(), beam.Beam(reinforced=True)
    pairs, member = beam.BeamGeometry(plain).springs(plain)
    assert (member == 1).sum() == 0
    pairs, member = beam.BeamGeometry(reinforced).springs(reinforced)
    assert (member == 1).sum() == round(reinforced.length / reinforced.element) - 1    # one row, end to end
    summary = beam.generate(beam.Beam(reinforced=True, deflection=5e-6), tmp_path / "b")
    screen = lammps_run.run("in.beam", tmp_path / "b", nprocs=2, log="log.beam")
    loop = [line for line in screen.splitlines() if line.startswith("Loop time")][-1]
    assert loop.endswith(f"with {summary['elements'] + 4} atoms")
    counts, _, history = beam.crack_types(tmp_path / "b", beam.Beam(reinforced=True))
    assert counts["tension"] == counts["shear"] == 0               # 5 micrometres: elastic
    assert history["c_load"][-1] > 0                               # the heads are pushed back
    text = beam.report(tmp_path / "b", beam.Beam(reinforced=True))
    assert "0 springs failed in tension, 0 in shear" in text and "no failure" in text
    assert (tmp_path / "b" / "crack-map.png").exists() and (tmp_path / "b" / "load-deflection.png").exists()


def test_bad_parameters():
    with pytest.raises(ParameterError, match="unknown frame"):
        frames.Frame(kind="igloo").validate()
    with pytest.raises(ParameterError, match="too deep for stories"):
        frames.Frame(element=1.5).validate()
    with pytest.raises(ParameterError, match="too deep for stories"):
        frames.Frame(element=0.4, across=6).validate()
    for across in (0, 1, 3, 2.5, True):
        with pytest.raises(ParameterError, match="across = .* whole number"):
            frames.Frame(across=across).validate()
    with pytest.raises(ParameterError, match="shaking = 8 s must be at most the duration"):
        frames.Frame(shaking=8.0, duration=7.0).validate()
    with pytest.raises(ParameterError, match="span"):
        beam.Beam(span=0.5).validate()


@pytest.mark.parametrize("element, across", [(0.4, 2), (0.2, 4)])
def test_a_face_crushes_at_concretes_compressive_strength_times_the_members_factor(element, across):
    """The pore spring is crushed at its share of the face's force: at that shortening the pore
    and element springs of touching elements (they touch at rest) carry compression x element
    together, times the member's strength factor (the pancake's columns weaken upwards)."""
    frame = frames.Frame(kind="pancake", element=element, across=across)
    geometry = frames.FrameGeometry(frame)
    pairs, member = geometry.springs()
    springs = frames.frame_springs(frame)
    _, table = frames.member_table(frame, geometry, springs, pairs, member)
    factors = geometry.strength_factors()
    for name, pore in table:
        shortening = float(pore.crush) / springs.kn_pore
        face_force = (springs.kn_pore + springs.kn_element) * shortening
        assert face_force == pytest.approx(factors[name] * frame.compression * element, rel=1e-5)
    assert len({pore.crush for _, pore in table}) > 1


@pytest.mark.parametrize("kind", sorted(frames.KINDS))
@pytest.mark.parametrize("element, across", [(0.4, 2), (0.2, 4)])
def test_a_storys_clear_height_is_its_column_rows(kind, element, across):
    """The crushed-story measure's clear height: from the footing row's or a floor's top face to
    the next floor's bottom face, the story's column rows times the element (a taller first
    story's too)."""
    frame = frames.Frame(kind=kind, element=element, across=across)
    geometry = frames.FrameGeometry(frame)
    levels = frames.level_masks(geometry.story, geometry.kind)
    clear = frames.clear_heights(geometry.points[:, :2], levels)
    assert clear == pytest.approx([(rows - across) * element for rows in geometry.rows])
    story = frame.layout()["story"]
    first = (story[0] if isinstance(story, tuple) else story) * frame.layout()["first_story"]
    assert clear[0] == pytest.approx(first - frame.section(), abs=element)


def test_a_story_come_down_onto_its_columns_debris_is_crushed():
    """The weak-floor frame's fourth story brought down to 40 % of its clear height, the floors
    above moved down as a block: its clear-height ratio is 0.4 (crushed), the other stories' 1,
    though the floors' centroids are still 53 % of the floor-to-floor height apart."""
    frame = frames.Frame(kind="weak-floor")
    geometry = frames.FrameGeometry(frame)
    levels = frames.level_masks(geometry.story, geometry.kind)
    start = geometry.points[:, :2]
    ratios = frames.clear_height_ratios(start, levels)
    clear = frames.clear_heights(start, levels)
    assert ratios(frames.level_centres(start, levels)) == pytest.approx(np.ones(7))
    weak = 3                                  # story 4, from the ground
    floor_below = start[levels[weak], 1].max()
    drop = 0.6 * clear[weak]
    fallen = start.copy()
    fallen[start[:, 1] > floor_below + 0.5 * frame.element, 1] -= drop
    centres = frames.level_centres(fallen, levels)
    measured = ratios(centres)
    assert measured[weak] == pytest.approx(0.4) and measured[weak] < collapse_modes.CRUSHED
    assert np.delete(measured, weak) == pytest.approx(np.ones(6))
    initial = np.diff(frames.level_centres(start, levels)[:, 1])
    floor_to_floor = np.diff(centres[:, 1])[weak] / initial[weak]
    assert floor_to_floor == pytest.approx(0.533, abs=0.001) and floor_to_floor > collapse_modes.CRUSHED


def test_spring_ends_are_rows_of_the_elements_sorted_by_id_and_a_missing_atom_is_named():
    ids = np.array([3, 7, 9])
    springs = {"atom1": np.array([7, 3]), "atom2": np.array([9, 9])}
    assert viewer.spring_ends(12, ids, springs).tolist() == [[1, 2], [0, 2]]
    with pytest.raises(ValueError, match=r"step 12: springs join atoms that are not among the elements: \[8\]"):
        viewer.spring_ends(12, ids, {"atom1": np.array([7]), "atom2": np.array([8])})
