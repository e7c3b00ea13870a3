"""Housner's rocking block (analysis/rocking.py) against its closed forms."""
import math

import numpy as np
import pytest

from edemgen.analysis import rocking
from edemgen.materials import G


def uniform_rectangle(width, height, n=60):
    """A rectangle of n x n equal cells standing on y = 0: (block, half-diagonal R)."""
    dx, dy = width / n, height / n
    x, y = np.meshgrid((np.arange(n) + 0.5) * dx - 0.5 * width, (np.arange(n) + 0.5) * dy)
    points = np.c_[x.ravel(), y.ravel()]
    masses = np.full(len(points), 1.0 / len(points))
    block = rocking.RockingBlock.of_body(points, masses, masses * (dx ** 2 + dy ** 2) / 12.0,
                                         (-0.5 * width, 0.5 * width))
    return block, 0.5 * math.hypot(width, height)


def test_a_uniform_rectangle_has_housners_parameters():
    """p^2 = 3 g / (4 R), alpha = atan(b / h), impacts keep 1 - 3/2 sin^2(alpha) of the
    angular velocity."""
    block, radius = uniform_rectangle(2.0, 10.0)
    assert block.p == pytest.approx(math.sqrt(3.0 * G / (4.0 * radius)), rel=1e-9)
    assert block.alpha == pytest.approx(math.atan(2.0 / 10.0), rel=1e-12)
    assert block.restitution == pytest.approx(1.0 - 1.5 * math.sin(block.alpha) ** 2, rel=1e-9)
    assert block.uplift_acceleration() == pytest.approx(G * 0.2)


def test_free_rocking_lands_at_the_closed_form_period():
    """Released at rest from theta_0 = alpha / 2 with no ground motion, a slender block (the
    linearised closed form holds to O(alpha^2)) lands at T / 4 and then every T / 2, T =
    (4 / p) arccosh(1 / (1 - theta_0 / alpha)): without losses every swing is as high as the
    first, and it never overturns."""
    block = rocking.RockingBlock(p=1.5, alpha=0.01, restitution=1.0)
    period = 1.0 / block.frequency_at(0.5)
    assert period == pytest.approx(4.0 / 1.5 * math.acosh(2.0))
    rocked = block.response(lambda t: 0.0, 2.2 * period, theta0=0.005)
    expected = period * (0.25 + 0.5 * np.arange(len(rocked.impacts)))
    assert len(rocked.impacts) == 4
    assert rocked.impacts == pytest.approx(expected, rel=1e-4)
    assert rocked.largest == pytest.approx(0.005, rel=1e-6) and rocked.overturned_at is None


def test_impacts_take_the_restitution_out_of_each_swing():
    """Each landing keeps `restitution` of the angular velocity, so the next swing is lower and
    shorter: its half period is (2 / p) arccosh(1 / (1 - theta_1 / alpha)), theta_1 the height
    the reduced speed reaches."""
    block = rocking.RockingBlock(p=1.0, alpha=0.01, restitution=0.9)
    rocked = block.response(lambda t: 0.0, 10.0, theta0=0.006)
    # linearised: theta'' = p^2 (theta - alpha); from rest at theta_0 the landing speed is
    # p sqrt(alpha^2 - (alpha - theta_0)^2); a swing that leaves the base at speed w rises to
    # theta with (alpha - theta)^2 = alpha^2 - (w / p)^2
    w = math.sqrt(0.01 ** 2 - 0.004 ** 2) * 0.9
    theta1 = 0.01 - math.sqrt(0.01 ** 2 - w ** 2)
    half = 2.0 * math.acosh(1.0 / (1.0 - theta1 / 0.01))
    assert rocked.impacts[1] - rocked.impacts[0] == pytest.approx(half, rel=1e-4)


def test_overturning_is_the_tilt_asked_for():
    """Pushed steadily above the uplift acceleration, the block tilts past 60 deg before it
    reaches 90 deg."""
    block, _ = uniform_rectangle(2.0, 10.0)
    push = lambda t: 1.2 * block.uplift_acceleration()      # noqa: E731
    past_60 = block.response(push, 30.0, overturn=math.radians(60.0)).overturned_at
    assert 0.0 < past_60 < block.response(push, 30.0).overturned_at


def test_a_body_off_its_centre_line_is_refused():
    with pytest.raises(ValueError, match="not symmetric"):
        rocking.RockingBlock.of_body([[0.2, 1.0]], [1.0], [0.0], (-0.5, 0.5))


def test_below_the_uplift_acceleration_the_block_does_not_move():
    block, _ = uniform_rectangle(2.0, 10.0)
    still = block.response(lambda t: 0.99 * block.uplift_acceleration(), 5.0)
    assert still.largest == 0.0 and still.impacts == [] and still.overturned_at is None
    pushed = block.response(lambda t: 1.2 * block.uplift_acceleration(), 30.0)
    assert pushed.overturned_at is not None


def test_slender_blocks_overturn_under_slow_motion_not_fast():
    """Housner's scale and frequency effect: the same 0.25 g overturns a block of alpha = 5 deg
    under a slow sine and leaves it standing under one four times faster."""
    block = rocking.RockingBlock(p=0.58, alpha=math.radians(5.0), restitution=1.0 - 1.5 * math.sin(0.087) ** 2)
    slow, fast = 0.2, 0.8
    assert block.response(rocking.ramped_sine(slow, 0.25 * G, 1.0 / slow), 16.0).overturned_at is not None
    standing = block.response(rocking.ramped_sine(fast, 0.25 * G, 1.0 / fast), 16.0)
    assert standing.overturned_at is None and standing.largest < block.alpha


def test_the_ramped_sine_is_fix_edem_excites():
    """The ground's acceleration is the second derivative of e u_s, as fix_edem_excite.rst
    defines it: zero at the start, the plain sine after the ramp, and in between the central
    second difference of the ground displacement e u_s."""
    f, amplitude, ramp = 0.5, 3.0, 2.0
    a = rocking.ramped_sine(f, amplitude, ramp)
    w = 2 * math.pi * f
    assert a(0.0) == pytest.approx(0.0, abs=1e-12)
    assert a(3.3) == pytest.approx(amplitude * math.sin(w * 3.3))

    def displacement(t):
        tau = min(t / ramp, 1.0)
        return tau ** 3 * (10 - 15 * tau + 6 * tau ** 2) * -amplitude * math.sin(w * t) / w ** 2
    h = 1e-4
    for t in (0.3, 1.0, 1.7):
        second = (displacement(t + h) - 2 * displacement(t) + displacement(t - h)) / h ** 2
        assert a(t) == pytest.approx(second, rel=1e-5)
