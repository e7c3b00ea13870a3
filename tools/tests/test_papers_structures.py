"""The verdicts of `edemgen papers structures` (reports/structures.py) on synthetic runs: each
claim's test must say no to the look-alike."""
import re

import pytest

from edemgen.reports import structures
from edemgen.scenes import bridge, frames


def member(springs, failed, lost_10, lost_50=None):
    return {"springs": springs, "failed": failed, "first_failure_s": lost_10, "lost_10pc_s": lost_10,
            "lost_50pc_s": lost_50}


def bridge_case(restrainers, pier2, pier3, pier3_failed, shear, top_moved=0.2, connection=1.0, on_ground=0.8,
                punched=None, punched_10=None):
    members = {"deck": member(100, 0, None), "pier2": member(50, 40 if pier2 else 2, pier2),
               "pier3": member(50, pier3_failed, pier3),
               "pier2 joints": member(6, 6, pier2), "pier3 joints": member(6, 3, connection),
               "restrainers": member(8, 8, restrainers), "pier2 punching": member(36, 0, None),
               "pier3 punching": member(36, 36 if punched else 0, punched_10 or punched, punched)}
    standing = pier3_failed <= 25 and top_moved <= 1.0
    state = {"intact": 1.0 - pier3_failed / 50, "top_moved_m": top_moved, "standing": standing,
             "largest_debris_t": 300.0 if standing else 2500.0}
    forces = {"pier2": {"assigned_t": 830.0, "at_first_failure_t": shear, "largest_before_10pc_t": shear}}
    return {"members": members, "pier3": state, "forces_at_failure": forces, "span_on_ground": on_ground,
            "scene": bridge.Bridge()}


def verdicts(rows):
    return [line.rsplit("|", 2)[-2].strip() for line in rows]


def test_the_papers_bridge_sequence():
    # restrainers, pier 2, the pier-3 connection, the slab on the ground, pier 3 standing, pier 2's strength
    assert verdicts(structures.bridge_rows(bridge_case(0.2, 0.4, None, 2, 800.0))) == ["yes"] * 6
    # pier 3 lost and pier 2 far below its strength: the case
    assert verdicts(structures.bridge_rows(bridge_case(0.19, 0.40, 1.49, 49, 335.0))) == \
        ["yes", "yes", "yes", "yes", "no", "no"]
    # pier 3 keeps its springs but its top has gone 1.8 m
    assert verdicts(structures.bridge_rows(bridge_case(0.2, 0.4, None, 2, 800.0, top_moved=1.8)))[4] == "no"
    # the connection before pier 2, the slab still up
    assert verdicts(structures.bridge_rows(bridge_case(0.2, 0.4, None, 2, 800.0, connection=0.3,
                                                       on_ground=0.1)))[2:4] == ["no", "no"]
    # pier 2 first, pier 3 before pier 2
    assert verdicts(structures.bridge_rows(bridge_case(0.5, 0.4, 0.3, 10, 800.0)))[:2] == ["no", "no"]


def test_the_connection_is_the_earlier_of_the_joints_and_the_punching_perimeter():
    # the deck punched around pier 3 before pier 2 failed, its joints after: the connection went first
    case = bridge_case(0.2, 0.4, None, 2, 800.0, connection=1.0, punched=0.3)
    assert verdicts(structures.bridge_rows(case))[2] == "no"
    assert "the deck's punching perimeter around it lost 10 % at 0.30 s" in structures.bridge_rows(case)[2]
    # a member that never lost a tenth of its springs is said so
    assert "pier 3 never lost 10 %" in structures.bridge_rows(case)[1]
    assert verdicts(structures.bridge_rows(bridge_case(0.2, 0.4, None, 2, 800.0, connection=None,
                                                       punched=0.9)))[2] == "yes"
    # the joints before pier 2, the perimeter after it: the connection went first
    assert verdicts(structures.bridge_rows(bridge_case(0.2, 0.4, None, 2, 800.0, connection=0.3,
                                                       punched=0.9)))[2] == "no"


def test_the_punching_row_counts_the_runs_with_the_papers_whole_sequence():
    def punching_case(strength=3e6, seed=1, perturb=0.0, **changes):
        case = bridge_case(0.2, 0.4, None, 2, 800.0, **changes)
        case["scene"] = bridge.Bridge(punching_shear=strength, seed=seed, perturb=perturb)
        return case

    whole = punching_case(punched=0.5)
    assert structures.papers_whole_sequence(whole)
    assert not structures.papers_whole_sequence(punching_case(punched=None))          # never punched
    assert not structures.papers_whole_sequence(punching_case(punched=0.3))           # before pier 2
    # the perimeter cracking before pier 2 fails is not yet its punching: half of it after pier 2 is
    assert structures.papers_whole_sequence(punching_case(punched=0.5, punched_10=0.3))
    assert not structures.papers_whole_sequence(punching_case(punched=0.5, on_ground=0.2))
    assert not structures.papers_whole_sequence(punching_case(punched=0.5, top_moved=3.0))
    pier2_intact = punching_case(7e5, punched=0.5)
    pier2_intact["members"]["pier2"] = member(50, 3, None)
    assert not structures.papers_whole_sequence(pier2_intact)
    # the row is the defaults' run and its copies
    copy = punching_case(seed=2, perturb=1e-6, punched=0.5, top_moved=3.0)
    text = structures.punching_row([whole, copy])
    assert verdicts([text]) == ["in 1 of 2 runs"]
    assert ("3 MPa (the defaults): pier 3 standing, pier 2 lost 80 % in all (it lost 10 % at 0.40 s), the perimeter "
            "around pier 3 lost half at 0.50 s (the whole sequence); seed 2: pier 3 down") in text
    # a run whose pier 2 never lost a tenth and whose perimeter never punched says so
    never = structures.punching_row([pier2_intact, punching_case(punched=None)])
    assert "pier 2 lost 6 % in all (it never lost 10 %)" in never
    assert "the perimeter around pier 3 never lost half" in never
    assert verdicts([structures.punching_row([copy])]) == ["no"]
    # the table: the defaults beside the other strengths, the deck's own labelled
    deck = punching_case(1e7, punched=None)
    table = "\n".join(structures.punching_section(whole, [pier2_intact, deck]))
    assert "| 3 MPa (the defaults) | 0.40 | never |" in table and "| 0.7 MPa | never | never |" in table
    assert "| 10 MPa (the deck's) | 0.40 |" in table
    assert table.count("| yes |") == 1


def test_pier_2_row_gives_its_loads_and_its_sections_strength_under_them():
    case = bridge_case(0.2, 0.4, None, 2, 800.0)
    assert "criterion" not in structures.bridge_rows(case)[5]
    case["pier_loads_at_first_failure"] = {"pier2": {"time_s": 0.47, "shear_t": 800.0, "pore_shear_t": 548.0,
                                                     "pore_axial_t": 1000.0, "end": "base", "end_failed_first": True,
                                                     "shear_span_m": 4.5,
                                                     "double_curvature_m": 4.0, "strength_t": 560.0,
                                                     "mid_height_peak_share": 1.7}}
    assert ("(0.96 of 830 t); 548 t of it in the pore springs (the rest in the element springs of touching "
            "elements), their axial load 1000 t; at the base (where its first spring failed) their moment / shear "
            "4.5 m (double curvature: 4.0 m); with their shear shared evenly, the first of them would fail (eq. 6) at "
            "560 t of it; the most loaded of them at mid-height carried 1.7 times an even share"
            ) in structures.bridge_rows(case)[5]


def undamaged(pier2, pier3, restrainers, amplitude=1.0, model=bridge.HINGE_FIXED):
    return {"peak_force_t": {"pier2": pier2, "pier3": pier3, "restrainers": restrainers},
            "peak_shear_along_across_t": {"pier2": [0.4 * pier2, 0.9 * pier2], "pier3": [0.3 * pier3, 0.95 * pier3]},
            "lateral_response": {"stiffness_GN_per_m": {"pier2": [0.18, 0.4], "pier3": [0.072, None]},
                                 "fit_r2": {"pier2": [0.98, 0.94], "pier3": [0.8, None]},
                                 "peak_drift_mm": {"pier2": [20.0, 25.0], "pier3": [21.0, 50.0]},
                                 "height_cubed_ratio": 2.6, "hinge_lift_mm": 190.0},
            "scene": bridge.Bridge(amplitude_g=amplitude, elastic_model=model)}


# the undamaged bridge shaken along the bridge and up, and along it alone
COMPONENTS = {"xz": undamaged(1200.0, 1000.0, 0.0, model=bridge.HINGE_FREE),
              "x": {**undamaged(1000.0, 500.0, 0.0, model=bridge.HINGE_FREE),
                    "lateral_response": {"hinge_lift_mm": 2.0}}}


def test_the_demand_rows_compare_the_undamaged_bridge_with_the_papers_fem():
    fixed, free = bridge.HINGE_FIXED, bridge.HINGE_FREE
    # the restrainers and pier 2 beyond their strengths, pier 2 taking 2.2 times pier 3's shear
    runs = {(fixed, 1.0): undamaged(2900.0, 2200.0, 9000.0), (free, 1.0): undamaged(3100.0, 1400.0, 0.0, model=free)}
    rows = structures.demand_rows(runs, 1.0, COMPONENTS)
    assert verdicts(rows) == ["yes", "yes"]
    assert "(1 g): the restrainers 9000 t with the hinge fixed; pier 2 3100 t with it free (2900 t fixed)" in rows[0]
    assert "3100 t / 1400 t = 2.21 (fixed: 1.32); along the bridge 1240 t / 420 t = 2.95, across it" in rows[1]
    # why: the stiffnesses' ratio (a missing one a dash) and the drifts'
    assert ("pier 2 is 2.50 times as stiff as pier 3 along the bridge and - times across it (the change of its "
            "mid-height shear over its top's drift; the cube of their free heights: 2.60), and pier 3's top drifts "
            "1.05 times as far as pier 2's along the bridge, 2.00 times across it") in rows[1]
    # and under the FEM's components
    assert ("shaken along the bridge and up, as the FEM was (`--shaken-axes xz`): 1200 t / 1000 t = 1.20, the deck's "
            "end rising 190 mm off the hinge's seat; shaken along it alone (`--shaken-axes x`): 1000 t / 500 t = 2.00, "
            "the deck's end rising 2 mm off the hinge's seat") in rows[1]
    # the piers sharing the shear evenly: the FEM's 2.24 not met
    runs[(free, 1.0)] = undamaged(1750.0, 1650.0, 0.0, model=free)
    assert verdicts(structures.demand_rows(runs, 1.0, COMPONENTS)) == ["yes", "no"]
    # pier 2 loaded below its 830 t with the hinge free, or the restrainers below their 1382 t
    runs[(free, 1.0)] = undamaged(800.0, 400.0, 0.0, model=free)
    assert verdicts(structures.demand_rows(runs, 1.0, COMPONENTS))[0] == "no"
    runs[(free, 1.0)], runs[(fixed, 1.0)] = undamaged(3100.0, 1400.0, 0.0, model=free), undamaged(2900.0, 2200.0, 1300.0)
    assert verdicts(structures.demand_rows(runs, 1.0, COMPONENTS))[0] == "no"
    # the rows read the runs at the amplitude they are given
    runs[(fixed, 0.5)], runs[(free, 0.5)] = undamaged(1500.0, 1300.0, 3500.0), undamaged(1100.0, 1000.0, 0.0, model=free)
    assert "(0.5 g): the restrainers 3500 t" in structures.demand_rows(runs, 0.5, COMPONENTS)[0]


def test_the_amplitude_section_tabulates_the_demands_and_the_collapse_at_the_records_peaks():
    default, record = bridge.Bridge().amplitude_g, structures.RECORD_PEAK_G
    elastic = {(model, amplitude): undamaged(1000.0 * amplitude * model, 900.0 * amplitude,
                                             3000.0 * amplitude if model == bridge.HINGE_FIXED else 0.0, amplitude, model)
               for model in (bridge.HINGE_FIXED, bridge.HINGE_FREE) for amplitude in (record, default)}
    case, weaker = bridge_case(0.2, 0.4, None, 2, 800.0, punched=0.5), bridge_case(0.2, 1.3, None, 2, 800.0, punched=0.9)
    weaker["scene"] = bridge.Bridge(amplitude_g=record)
    text = "\n".join(structures.amplitude_section(case, elastic, weaker))
    assert f"| member | the FEM's demand | hinge fixed, {record:g} g | hinge free, {record:g} g |" in text
    # pier 2 with the hinge free at the default: its peak, along and across the bridge
    assert "| pier2 | 3110 (hinge free) | 500 (200, 450) | 1000 (400, 900) | 1000 (400, 900) | 2000 (800, 1800) |" in text
    # the free hinge has no restrainers
    assert "| restrainers | 2750 (hinge fixed) | 1500 | none | 3000 | none |" in text
    assert "3.7 times its strength" in text
    assert "pier 2 carries 1000 t with the hinge fixed, 32 % of the FEM's 3110 t, and 2000 t with it free (64 %)" in text
    # the collapse at the record's peaks: pier 2 after the punch at pier 3, not the paper's sequence
    lines = text.splitlines()
    assert next(line for line in lines if line.startswith(f"| {record:g} g |")).endswith("| no |")
    assert next(line for line in lines if line.startswith(f"| {default:g} g |")).endswith("| yes |")


def test_perturbed_copies_turn_a_verdict_into_a_count_where_they_disagree():
    defaults = bridge_case(0.2, 0.4, None, 2, 800.0, on_ground=0.3)        # pier 3 stands, the slab is up
    copies = [bridge_case(0.2, 0.4, 1.0 + k, 30, 800.0, on_ground=0.7) for k in range(3)]
    for k, copy in enumerate(copies):
        copy["scene"] = bridge.Bridge(perturb=1e-6, seed=k + 1)
    agreeing = [bridge_case(0.2, 0.4, None, 2, 800.0, on_ground=0.3)]
    assert verdicts(structures.bridge_rows(defaults, agreeing))[3:5] == ["no", "yes"]
    rows = structures.bridge_rows(defaults, copies)
    assert verdicts(rows)[3:5] == ["in 3 of 4 runs", "in 1 of 4 runs"]
    assert "in 1 of 4 runs (the defaults and copies moved by up to 1 um)" in rows[4]
    text = "\n".join(structures.copies_section(defaults, copies))
    assert "| seed 3 |" in text and "Pier 3 stands in 1 of 4 runs" in text
    assert "largest debris force on pier 3 (t)" in text and "| 2500 |" in text    # the fallen copies' column
    assert not re.search(r"pier3 \d", text.split("Spread")[1])    # pier 3 lost 10 % in the copies only


def frame_case(first_story):
    names = frames.FrameGeometry(frames.Frame(kind="pancake")).member_names()
    members = {name: member(10, 0, None) for name in names}
    members[f"story {first_story} columns"] = member(10, 5, 1.0)
    members["story 1 columns"] = member(10, 5, 2.0) if first_story != 1 else members["story 1 columns"]
    return {"members": members, "frame": frames.Frame(kind="pancake"),
            "mode": {"matches": True, "measured": "stories crushed: all", "criterion": "every story"}}


def test_fracture_begins_in_the_upper_columns():
    assert structures.first_failed_columns(frame_case(4)) == 4
    assert verdicts(structures.frame_paper_rows({"pancake": frame_case(4)}))[0] == "yes"
    assert verdicts(structures.frame_paper_rows({"pancake": frame_case(2)}))[0] == "no"


def test_the_finer_resolution_says_where_the_answer_changes():
    def finer(case, matches, **times):
        changed = {**case, "members": {name: dict(entry) for name, entry in case["members"].items()},
                   "mode": {**case["mode"], "matches": matches}, "summary": {"elements": 4000}, "wall_s": 80.0}
        for name, t in times.items():
            changed["members"][name]["lost_10pc_s"] = t
        return changed

    cases = {kind: {**frame_case(4), "summary": {"elements": 1000}, "wall_s": 10.0} for kind in ("pancake", "slender")}
    fine = {"pancake": finer(cases["pancake"], True, **{"story 4 columns": 1.1, "story 1 columns": 2.3}),
            "slender": finer(cases["slender"], False, **{"story 4 columns": 2.5})}
    defaults = {**bridge_case(0.2, 0.4, None, 2, 800.0), "summary": {"elements": 5000}, "wall_s": 100.0}
    pier3_down = {**bridge_case(0.2, 0.4, 0.6, 40, 800.0), "summary": {"elements": 16000}, "wall_s": 600.0}
    comparisons = structures.resolution_comparisons(cases, fine, defaults, pier3_down)
    row = structures.resolution_row(comparisons)
    # the slender frame loses its mode and its order at the finer elements; the pancake keeps both
    assert verdicts([row]) == ["in 1 of 2 frames"]
    assert ("the paper's mode, which 2 of 2 frames show at the defaults, kept by 1 of them; lost at the finer size: "
            "slender; the failure sequence the same in 1 of 2") in row
    assert "every member's 10 % time within 20 % in 1 of 2" in row
    # a frame without the mode at either size does not count for the claim, and is named
    cases["slender"]["mode"] = {**cases["slender"]["mode"], "matches": False}
    row = structures.resolution_row(structures.resolution_comparisons(cases, fine, defaults, pier3_down))
    assert verdicts([row]) == ["yes"] and "which 1 of 2 frames show at the defaults, kept by 1 of them; at neither " \
        "size: slender;" in row
    text = "\n".join(structures.resolution_section(comparisons))
    assert ("| frame pancake | 1000 / 4000 | 10 / 80 | the paper's mode: yes / the paper's mode: yes | the same: "
            "story 4 columns -> story 1 columns | story 1 columns 2.00 / 2.30 (+15 %), story 4 columns 1.00 / 1.10 "
            "(+10 %) | yes |") in text
    assert "story 1 columns -> story 4 columns" in text.split("| frame slender |")[1]
    # pier 3 falls at the finer elements: a member failing in one run only is not the same answer
    bridge_line = text.split("| bridge |")[1]
    assert "pier 3 standing, the slab on the ground / pier 3 down, the slab on the ground" in bridge_line
    assert "pier3 never / 0.60" in bridge_line and "| no |" in bridge_line
    pier3_down["scene"] = bridge.Bridge(radius=0.35)
    rounding = structures.resolution_section(structures.resolution_comparisons(cases, fine, defaults, pier3_down))[-2]
    assert rounding == ("The bridge's members come out as whole elements (the lattice's size, the scene's in brackets): "
                        "r = 0.5 m: deck depth 2.00 m (2.15), deck width 17.00 m (16.8), pier 3 height 12.00 m "
                        "(12.25); r = 0.35 m: deck depth 2.10 m (2.15), column along the deck 2.10 m (2), column across "
                        "it 2.80 m (3), pier 2 height 9.10 m (9), pier 3 height 12.60 m (12.25).")


def test_the_bridge_at_three_sizes_names_the_members_whose_times_the_two_finest_agree_on():
    def sized(radius, elements, pier2, pier3, shear):
        case = bridge_case(0.2, pier2, pier3, 40 if pier3 else 2, shear, top_moved=5.0 if pier3 else 0.1)
        return {**case, "scene": bridge.Bridge(radius=radius), "summary": {"elements": elements}, "wall_s": 60.0}

    # pier 2 at 2.9 s at the coarsest size, 0.48 s at both finer ones; pier 3 falls at one of them only
    runs = [sized(0.5, 5566, 2.9, 5.2, 754.0), sized(0.35, 16044, 0.48, None, None), sized(0.25, 41298, 0.50, 5.4, 835.0)]
    text = "\n".join(structures.bridge_sizes_section(*runs))
    assert ("| 0.5 | 5566 | 60 | 2.90 | 5.20 | 2.90 | 1.00 | 0.20 | never | never | 0 | 20 % | 5.0 | 2500 | 80 % | pier 3 down, "
            "the slab on the ground | 754 t of 830 t |") in text
    assert ("| 0.35 | 16044 | 60 | 0.48 | never | 0.48 | 1.00 | 0.20 | never | never | 0 | 96 % | 0.1 | 300 | 80 % | "
            "pier 3 standing, the slab on the ground | never failed |") in text
    assert ("Between r = 0.35 and 0.25 m the 10 % times agree within 20 % for pier2, pier2 joints, pier3 joints, "
            "restrainers, not for pier3; the failure sequence is not the same.") in text
    with pytest.raises(ValueError, match="coarsest elements to the finest"):
        structures.bridge_sizes_section(runs[1], runs[0], runs[2])


def test_a_times_change_is_in_whole_per_cent_without_a_negative_zero():
    assert structures.change_text(2.0, 2.3) == " (+15 %)"
    assert structures.change_text(0.3300, 0.3299) == " (+0 %)"
    assert structures.change_text(1.0, 0.5) == " (-50 %)"
    assert structures.change_text(None, 1.0) == structures.change_text(1.0, None) == ""
