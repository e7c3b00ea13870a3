"""The collapse-mode tests of analysis/collapse_modes.py on synthetic histories, and the
fragments of analysis/fragments.py on small graphs: each test must tell the mode from its
look-alike."""
import numpy as np
import pytest

from edemgen.analysis import collapse_modes as cm
from edemgen.analysis import fragments

TIMES = np.linspace(0.0, 4.0, 41)


def history(stories, crushed=(), tilt=None, intact=None, weak=None, vertical=None, off=None):
    """A synthetic run: crushed {story: time}, tilt {level: (start time, degrees per s)},
    intact {member name: time its springs all fail} (others stay intact); vertical {story:
    time} the vertical ratios' crushing (None: as crushed's), off {story: (from, to)} the times
    its top floor is not over the level below (to None: the end)."""
    def ratios_of(times_crushed):
        ratios = np.ones((len(TIMES), stories))
        for story, t in dict(times_crushed).items():
            ratios[TIMES >= t, story - 1] = 0.2
        return ratios

    over = np.ones((len(TIMES), stories), dtype=bool)
    for story, (start, end) in (off or {}).items():
        over[(TIMES >= start) & (TIMES <= (np.inf if end is None else end)), story - 1] = False
    tilts = {level: np.zeros_like(TIMES) for level in range(stories + 1)}
    for level, (start, rate) in (tilt or {}).items():
        tilts[level] = np.clip((TIMES - start) * rate, 0.0, None)
    failing = intact or {}

    def share(part):
        return np.mean([np.where(TIMES >= failing.get(name, np.inf), 0.0, 1.0) for name in part], axis=0)

    return cm.CollapseHistory(TIMES, ratios_of(crushed), tilts, share, stories, weak,
                              vertical_ratios=ratios_of(crushed if vertical is None else vertical), over_level_below=over)


def everything(stories):
    return cm.above(1, stories) | {"story 1 columns"}


def test_pancake_needs_every_story_crushed():
    assert cm.pancake(history(5, {s: 1.0 + 0.2 * s for s in range(1, 6)}))["matches"]
    assert not cm.pancake(history(5, {4: 1.0, 5: 1.2}))["matches"]


def test_soft_story_is_the_first_story_alone_with_the_rest_intact():
    assert cm.soft_story(history(5, {1: 1.0}, weak=1))["matches"]
    crushed_on = cm.soft_story(history(5, {1: 1.0, 2: 1.5, 3: 2.0}, weak=1))
    assert not crushed_on["matches"] and "stories crushed: 1 at 1.00 s, 2 at 1.50 s, 3 at 2.00 s" in crushed_on["measured"]
    shattered = {name: 2.0 for name in cm.above(1, 5)}
    assert not cm.soft_story(history(5, {1: 1.0}, intact=shattered, weak=1))["matches"]


def test_weak_floor_keeps_the_stories_above_and_below():
    assert cm.weak_floor(history(7, {4: 1.0}, weak=4))["matches"]
    below_broken = {name: 2.0 for name in cm.below(4)}
    assert not cm.weak_floor(history(7, {4: 1.0}, intact=below_broken, weak=4))["matches"]
    assert not cm.weak_floor(history(7, {1: 1.0}, weak=4))["matches"]


def test_slender_overturns_as_a_body():
    assert cm.slender(history(12, tilt={0: (1.0, 40.0)}))["matches"]             # 60 deg at 2.5 s
    broken_first = {name: 2.0 for name in everything(12)}
    assert not cm.slender(history(12, tilt={0: (1.0, 40.0)}, intact=broken_first))["matches"]
    assert not cm.slender(history(12, tilt={0: (1.0, 5.0)}))["matches"]         # rocks, 15 deg


def test_tumbling_rotates_the_part_above_the_weak_story():
    assert cm.tumbling(history(12, {4: 1.0}, tilt={4: (1.0, 30.0)}, weak=4))["matches"]
    shattered = {name: 1.2 for name in cm.above(4, 12)}
    assert not cm.tumbling(history(12, {4: 1.0}, tilt={4: (1.0, 30.0)}, intact=shattered, weak=4))["matches"]
    assert not cm.tumbling(history(12, {4: 1.0}, tilt={0: (1.0, 30.0)}, weak=4))["matches"]


def test_cypress_upper_deck_comes_down_onto_the_lower_one_after_the_hinges():
    """Judged on the vertical ratios: a deck that came down reads as a story of full height by
    the distance between the decks when it racked sideways (crushed stays empty here)."""
    def cypress(vertical, hinges_lost_at=1.0, off=None):
        return cm.cypress(history(2, vertical=vertical, off=off), hinges_lost_at=hinges_lost_at)

    assert cypress({2: 1.5})["matches"]
    assert not cm.cypress(history(2, {2: 1.5}, vertical={}), hinges_lost_at=1.0)["matches"]   # not vertically
    assert not cypress({2: 1.5, 1: 1.6})["matches"]                        # the lower story came down too
    assert not cypress({2: 1.5}, hinges_lost_at=None)["matches"]
    assert not cypress({2: 1.5}, hinges_lost_at=2.0)["matches"]            # before the hinges
    beside = cypress({2: 1.5}, off={2: (1.4, None)})                       # fell beside it
    assert not beside["matches"] and "its deck not over the lower one" in beside["measured"]
    # a deck sliding over the lower one's end rests on it from where it last came over it
    crossed = cypress({2: 1.5}, off={2: (1.4, 2.05)})
    assert crossed["matches"] and "on the lower one from 2.10 s" in crossed["measured"]
    assert not cypress({2: 1.5}, off={2: (2.0, None)})["matches"]
    always = cypress({2: 0.0}, hinges_lost_at=0.0)                         # on it from the first snapshot
    assert always["matches"] and "from 0.00 s" in always["measured"]


def test_fragments_are_the_connected_pieces():
    # 0-1-2 joined, 3-4 joined, 5 loose, 6 fixed (left out) joined to 5
    pairs = [(0, 1), (1, 2), (3, 4), (5, 6)]
    movable = np.array([True] * 6 + [False])
    sizes = fragments.fragment_sizes(pairs, 7, movable)
    assert list(sizes) == [3, 2, 1]
    table = fragments.size_distribution(sizes)
    assert table["classes"]["1"] == (1, 1 / 6) and table["classes"]["2-9"] == (2, 5 / 6)
    assert table["largest"] == 3 and table["fragments"] == 3 and table["elements"] == 6


def test_a_rigid_motion_has_no_deviation_and_a_sheared_part_has():
    rng = np.random.default_rng(3)
    start = rng.uniform(0.0, 10.0, (50, 2))
    angle = np.radians(25.0)
    turn = np.array([[np.cos(angle), np.sin(angle)], [-np.sin(angle), np.cos(angle)]])
    deviation, rotation = cm.rigid_deviation(start, start @ turn + [3.0, -1.0])    # 25 deg anticlockwise
    assert deviation < 1e-12 and rotation == pytest.approx(25.0)
    assert cm.rigid_deviation(start, start @ turn.T)[1] == pytest.approx(-25.0)
    sheared = start @ np.array([[1.0, 0.0], [0.5, 1.0]])
    assert cm.rigid_deviation(start, sheared)[0] > 0.1
    mirrored = start * [-1.0, 1.0]                   # no rotation makes a mirror image
    assert cm.rigid_deviation(start, mirrored)[0] > 0.5


def test_a_part_is_a_block_up_to_the_rotation_where_it_first_deforms():
    rotation = 10.0 * TIMES

    def block(deviation):
        return cm.CollapseHistory(TIMES, np.ones((len(TIMES), 12)), {4: rotation}, lambda part: np.ones(len(TIMES)),
                                  12, 4, lambda level: (deviation, rotation))

    deforms_at_2 = np.where(TIMES < 2.0, 0.01, 0.3)
    assert block(deforms_at_2).rigid_up_to(4) == pytest.approx(19.0)
    assert "a rigid block (within 5% of its size) up to 19 deg" in cm.tumbling(block(deforms_at_2))["measured"]
    back_in_shape_later = np.where((TIMES >= 2.0) & (TIMES < 3.0), 0.3, 0.01)
    assert block(back_in_shape_later).rigid_up_to(4) == pytest.approx(19.0)
    assert block(np.full(len(TIMES), 0.3)).rigid_up_to(4) == 0.0
    assert block(np.full(len(TIMES), np.nan)).rigid_up_to(4) == 0.0
