"""The six collapse modes of "Simulation of collapse of structures due to earthquakes using the
extended distinct element method" (the collapse paper), each recognised from a frame run.

The measures, from a frame's snapshots and failure log (frames.FrameRun gathers them):
  story height ratio: the story's clear height (between the faces of the floors below and
    above it, the footing row for the first) over its initial value, the floors' faces
    followed by their centroids; a story is crushed when it falls below CRUSHED. The clear
    height, not the floor-to-floor one: a floor beam keeps its depth when the columns under it
    are crushed, so a story that came down onto its columns' debris kept 43-60 % of its
    floor-to-floor height, on either side of CRUSHED as the debris lay, and 26-48 % of its clear
    height (the weak-floor frame at 0.5-0.8 g);
  tilt of the part above a level: the angle from vertical of the line from that floor's
    centroid (the ground's for the whole frame) to the roof's;
  intact share of a part: the fraction of its pore springs that have not failed (a cracked
    two-stage spring has failed), from the failure log;
  rigidity of the part above a level: how far its elements are from the best rigid motion
    (rotation and translation, least squares) of their initial places, RMS over the part's
    radius of gyration; the part moves as a block while that stays below RIGID.
Each mode is a test on them with its criterion written out; the report prints both.
"""
from dataclasses import dataclass

import numpy as np

CRUSHED = 0.5          # a story below half its clear height is crushed
OVERTURNED = 60.0      # degrees: a frame tilted past it has overturned
MOSTLY_INTACT = 0.5    # "largely intact": at least half of the part's springs
RIGID = 0.05           # a part within 5 % of its size (RMS) of a rigid motion moves as a block


@dataclass
class CollapseHistory:
    """times (s); ratios (times x stories); tilts {level: degrees over time}, level 0 the ground
    and s the floor on top of story s; intact(part) -> share over time, part a set of member
    names; stories; weak: the kind's weak story (1-based) or None; vertical_ratios (times x
    stories) and over_level_below (times x stories, bool): the vertical story height ratios and
    whether each story's top floor is over the level below it."""
    times: np.ndarray
    ratios: np.ndarray
    tilts: dict
    intact: object
    stories: int
    weak: int = None
    rigid_motion: object = None    # level -> (deviation from a rigid motion, its rotation in deg) over time
    vertical_ratios: np.ndarray = None
    over_level_below: np.ndarray = None

    def rigid_up_to(self, level):
        """The largest rotation (deg) the part above level reaches while it moves as a block
        (deviation below RIGID from the start), or None without the measure."""
        if self.rigid_motion is None:
            return None
        deviation, rotation = self.rigid_motion(level)
        broken = np.flatnonzero(~(deviation < RIGID))      # a NaN deviation is no block either
        rigid = broken[0] if len(broken) else len(deviation)
        return float(np.abs(rotation[:rigid]).max()) if rigid else 0.0

    def crushed_at(self, story):
        """Time story (1-based) is first crushed, or None."""
        below = np.flatnonzero(self.ratios[:, story - 1] < CRUSHED)
        return float(self.times[below[0]]) if len(below) else None

    def first_crushed(self):
        times = {s: self.crushed_at(s) for s in range(1, self.stories + 1)}
        crushed = {s: t for s, t in times.items() if t is not None}
        return min(crushed, key=crushed.get) if crushed else None

    def tilted_past(self, level, degrees):
        past = np.flatnonzero(self.tilts[level] > degrees)
        return float(self.times[past[0]]) if len(past) else None

    def intact_share(self, part, when=None):
        """The share of part's springs intact at time `when` (the end if None)."""
        share = self.intact(part)
        return float(share[-1] if when is None else np.interp(when, self.times, share))


def rigid_deviation(initial, current):
    """(deviation, rotation in deg) of points `current` (N, 2) from the best rigid motion of
    their places `initial` (Kabsch's least squares rotation about the centroids): the RMS
    distance over the RMS distance of `initial` from its centroid."""
    start, now = initial - initial.mean(axis=0), current - current.mean(axis=0)
    u, _, vt = np.linalg.svd(start.T @ now)
    turn = u @ np.diag([1.0, np.sign(np.linalg.det(u @ vt))]) @ vt      # start @ turn ~ now
    residual = now - start @ turn
    spread = (start ** 2).sum(axis=1).mean()
    return float(np.sqrt((residual ** 2).sum(axis=1).mean() / spread)), float(np.degrees(np.arctan2(turn[0, 1], turn[0, 0])))


def above(story, stories):
    """Member names of the part above story (1-based): the floor on top of it and everything
    higher."""
    return {f"floor {s}" for s in range(story, stories + 1)} | {f"story {s} columns" for s in range(story + 1, stories + 1)}


def below(story):
    """Member names of the stories under story (1-based) and their floors."""
    return {f"floor {s}" for s in range(1, story)} | {f"story {s} columns" for s in range(1, story)}


def _result(verdict, criterion, measured):
    return {"matches": bool(verdict), "criterion": criterion, "measured": measured}


def _crushed_list(h):
    crushed = [(s, h.crushed_at(s)) for s in range(1, h.stories + 1) if h.crushed_at(s) is not None]
    return ", ".join(f"{s} at {t:.2f} s" for s, t in sorted(crushed, key=lambda c: c[1])) or "none"


def pancake(h):
    crushed = [s for s in range(1, h.stories + 1) if h.crushed_at(s) is not None]
    return _result(len(crushed) == h.stories,
                   f"every story crushed (clear height below {CRUSHED:.0%} of its initial)",
                   f"stories crushed: {_crushed_list(h)}")


def _weak_story_alone(h, story, name):
    first = h.first_crushed()
    up = h.intact_share(above(story, h.stories)) if story < h.stories else 1.0
    down = h.intact_share(below(story)) if story > 1 else 1.0
    others = [s for s in range(1, h.stories + 1) if s != story and h.crushed_at(s) is not None]
    criterion = (f"{name} (story {story}) crushed first, no other story crushed, and the stories above"
                 + (" and below" if story > 1 else "") + f" keep at least {MOSTLY_INTACT:.0%} of their springs")
    measured = (f"stories crushed: {_crushed_list(h)}; springs intact at the end above story {story} "
                f"{100 * up:.0f} %" + (f", below it {100 * down:.0f} %" if story > 1 else ""))
    verdict = first == story and not others and up >= MOSTLY_INTACT and down >= MOSTLY_INTACT
    return _result(verdict, criterion, measured)


def soft_story(h):
    return _weak_story_alone(h, 1, "the soft first story")


def weak_floor(h):
    return _weak_story_alone(h, h.weak, "the weak middle floor")


def _as_a_block(h, level):
    """The rigid-motion measure of the part above level, as the report prints it."""
    angle = h.rigid_up_to(level)
    return "" if angle is None else f"; a rigid block (within {RIGID:.0%} of its size) up to {angle:.0f} deg"


def slender(h):
    t60 = h.tilted_past(0, OVERTURNED)
    share = h.intact_share(above(1, h.stories), t60) if t60 is not None else None
    measured = (f"largest tilt {h.tilts[0].max():.0f} deg" if t60 is None else
                f"past {OVERTURNED:g} deg at {t60:.2f} s with {100 * share:.0f} % of the springs above story 1 "
                "intact") + _as_a_block(h, 0)
    return _result(t60 is not None and share >= MOSTLY_INTACT,
                   f"the frame tilts past {OVERTURNED:g} deg as a body: at that moment at least {MOSTLY_INTACT:.0%} "
                   "of the springs above the first story intact", measured)


def tumbling(h):
    level = h.weak
    t30 = h.tilted_past(level, 30.0)
    part = above(level, h.stories)
    share = h.intact_share(part, t30) if t30 is not None else None
    measured = (f"largest tilt of the part above story {level}: {h.tilts[level].max():.0f} deg" if t30 is None else
                f"the part above story {level} past 30 deg at {t30:.2f} s with {100 * share:.0f} % of its "
                "springs intact") + _as_a_block(h, level)
    return _result(t30 is not None and share >= MOSTLY_INTACT,
                   f"the part above the weak story {level} rotates as a block past 30 deg: at that moment at least "
                   f"{MOSTLY_INTACT:.0%} of its springs intact", measured)


def cypress(h, hinges_lost_at):
    """The upper deck comes down onto the lower one and rests on it: measured vertically, since
    a portal that racks sideways off the lower deck, or falls beside it, keeps its distance
    from it; at the end, since a deck sliding over the lower one's end crosses it on its way.
    hinges_lost_at: when the hinges (their joints and pedestals) lost half their springs."""
    upper, lower = h.vertical_ratios[:, 1], float(h.vertical_ratios[:, 0].min())
    on_it = (upper < CRUSHED) & h.over_level_below[:, 1]
    off = np.flatnonzero(~on_it)
    first_resting = off[-1] + 1 if len(off) else 0      # the first snapshot of those on it to the end
    hinge_text = f"{hinges_lost_at:.2f} s" if hinges_lost_at is not None else "never"
    end = f"the upper story at {100 * upper[-1]:.0f} % of its clear height at the end"
    since = float(h.times[first_resting]) if first_resting < len(on_it) else None
    if since is not None:
        deck = f"the upper deck on the lower one from {since:.2f} s ({end})"
    else:
        deck = end + ("" if h.over_level_below[-1, 1] else ", its deck not over the lower one")
    after_hinges = since is not None and hinges_lost_at is not None and since >= hinges_lost_at
    return _result(after_hinges and lower >= CRUSHED,
                   f"the hinges (their joints and pedestals) lose half their springs, then the upper deck comes down "
                   f"onto the lower deck and rests on it (at the end the upper story's clear height, vertically, "
                   f"below {CRUSHED:.0%} of its initial, with the upper deck's centroid over the lower deck) while the "
                   f"lower story stands (its clear height at least {CRUSHED:.0%} throughout)",
                   f"hinges lost half at {hinge_text}; {deck}; the lower story's clear height at least "
                   f"{100 * lower:.0f} %")


MODES = {"pancake": pancake, "soft-story": soft_story, "weak-floor": weak_floor, "slender": slender,
         "tumbling": tumbling, "cypress": cypress}
