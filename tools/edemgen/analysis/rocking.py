"""A rigid body rocking on a rigid base under horizontal ground acceleration: the inverted
pendulum of Housner ("The behavior of inverted pendulum structures during earthquakes").

Once its anchors have cracked, a slender frame stands on its footing like a block: it lifts
off one corner when the ground's acceleration exceeds g tan(alpha) and rocks about its two
base corners. About a corner O, rotated by theta away from the vertical through its centre of
mass (s = +1 about the right corner, -1 about the left one):

    theta'' = -p^2 [ s sin(alpha - s theta) + (a_g / g) cos(alpha - s theta) ],
    p^2 = m g R / I_O,

R the distance from O to the centre of mass, alpha the angle of that line from the
vertical, I_O the moment of inertia about O. At each impact (theta through 0) the
angular velocity falls by the factor 1 - 2 m R^2 sin^2(alpha) / I_O (angular momentum kept
about the new corner). Its free rocking period grows with the amplitude theta_0 (the
linearised equations, alpha small):

    T = (4 / p) arccosh(1 / (1 - theta_0 / alpha)),

so a block rocks in resonance with ground motion far slower than its elastic sway. That is
why the slender frame's sine is at its rocking frequency (scenes/frames.py).
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ..materials import G


@dataclass(frozen=True)
class Rocking:
    overturned_at: float   # s: when it rotated past the overturning angle asked for; None: it stayed up
    largest: float         # rad: the largest |theta|
    impacts: list          # s: the times the block landed back on its base


@dataclass(frozen=True)
class RockingBlock:
    p: float               # rad/s: the frequency parameter sqrt(m g R / I_O)
    alpha: float           # rad: the slenderness angle at the corners
    restitution: float     # angular velocity kept across an impact

    @classmethod
    def of_body(cls, points, masses, inertias, corners):
        """The block of point masses (x, y) with their own moments of inertia, rocking on the
        corners (x_left, x_right) of its base at height 0 (points' y measured from it). The
        parameters are taken about the right corner: the body must be symmetric about the
        vertical through its centre of mass, as the frames are."""
        points, masses = np.asarray(points, dtype=float), np.asarray(masses, dtype=float)
        m = masses.sum()
        centre = masses @ points / m
        if not math.isclose(centre[0] - corners[0], corners[1] - centre[0], rel_tol=1e-6):
            raise ValueError(f"the body is not symmetric: its centre of mass is at x = {centre[0]:g} between the "
                             f"corners {corners}")
        right = np.array([corners[1], 0.0])
        arm = centre - right
        radius = math.hypot(*arm)
        inertia = float(masses @ ((points - right) ** 2).sum(axis=1) + np.sum(inertias))
        alpha = math.atan2(-arm[0], arm[1])
        return cls(math.sqrt(m * G * radius / inertia), alpha,
                   1.0 - 2.0 * m * radius ** 2 * math.sin(alpha) ** 2 / inertia)

    def uplift_acceleration(self):
        """m/s^2: the ground acceleration that lifts the block off a corner."""
        return G * math.tan(self.alpha)

    def frequency_at(self, amplitude_ratio):
        """Hz: the free rocking frequency at the amplitude theta_0 = amplitude_ratio alpha."""
        return self.p / (4.0 * math.acosh(1.0 / (1.0 - amplitude_ratio)))

    def response(self, acceleration, duration, theta0=0.0, overturn=0.5 * math.pi):
        """How the block moves under the ground acceleration a_g(t) (m/s^2) for `duration`
        seconds, from rest at the tilt theta0 (rad), overturned once it rotates past
        `overturn` (rad): a Rocking."""
        t, theta, omega = 0.0, theta0, 0.0
        largest, impacts = abs(theta0), []
        while t < duration:
            if omega == 0.0 and theta == 0.0:
                t = self._next_uplift(acceleration, t, duration)
                if t is None:
                    break
                corner, theta = -np.sign(acceleration(t)), 0.0
            else:
                corner = np.sign(theta) if theta != 0.0 else np.sign(omega)
            t, theta, omega, peak, overturned = self._rock(acceleration, t, theta, omega, corner, duration, overturn)
            largest = max(largest, peak)
            if overturned:
                return Rocking(t, largest, impacts)
            if theta == 0.0:
                impacts.append(t)
                omega *= self.restitution
                if abs(omega) < 1e-9 * self.p:
                    omega = 0.0
        return Rocking(None, largest, impacts)

    def _next_uplift(self, acceleration, start, duration):
        """First time after `start` at which |a_g| exceeds the uplift acceleration."""
        grid = np.linspace(start, duration, max(2, int((duration - start) / 1e-3) + 1))
        above = np.flatnonzero(np.abs([acceleration(t) for t in grid]) > self.uplift_acceleration())
        return float(grid[above[0]]) if len(above) else None

    def _rock(self, acceleration, t0, theta0, omega0, corner, duration, overturn):
        """Rock about one corner from (theta0, omega0) until the block lands (theta = 0),
        overturns (|theta| = overturn) or the time is up: (t, theta, omega, peak |theta|,
        overturned)."""
        p2, alpha = self.p ** 2, self.alpha

        def rhs(t, y):
            theta, omega = y
            return [omega, -p2 * (corner * math.sin(alpha - corner * theta)
                                  + acceleration(t) / G * math.cos(alpha - corner * theta))]

        def lands(t, y):
            return y[0]
        lands.terminal, lands.direction = True, -corner

        def overturns(t, y):
            return abs(y[0]) - overturn
        overturns.terminal = True

        # from the base, start just off it so that the landing event does not fire at once
        y0 = [theta0 if theta0 != 0.0 else corner * 1e-12, omega0]
        solution = solve_ivp(rhs, (t0, duration), y0, events=(lands, overturns), max_step=0.01,
                             rtol=1e-9, atol=1e-12)
        peak = float(np.abs(solution.y[0]).max())
        if solution.t_events[1].size:
            return float(solution.t_events[1][0]), corner * overturn, 0.0, overturn, True
        if solution.t_events[0].size:
            return float(solution.t_events[0][0]), 0.0, float(solution.y_events[0][0][1]), peak, False
        return duration, float(solution.y[0][-1]), float(solution.y[1][-1]), peak, False


def ramped_sine(frequency, amplitude, ramp):
    """a_g(t) of fix edem/excite's sine with its ramp (the quintic smoothstep envelope e on the
    displacement: a_g = (e u_s)'' with u_s = -A sin(w t) / w^2; see fix_edem_excite.rst)."""
    w = 2.0 * math.pi * frequency

    def acceleration(t):
        tau = min(t / ramp, 1.0) if ramp > 0 else 1.0
        e = tau ** 3 * (10 - 15 * tau + 6 * tau ** 2)
        de = 30 * tau ** 2 * (1 - tau) ** 2 / ramp if 0 < tau < 1 else 0.0
        d2e = 60 * tau * (1 - tau) * (1 - 2 * tau) / ramp ** 2 if 0 < tau < 1 else 0.0
        u, v, a = -amplitude * math.sin(w * t) / w ** 2, -amplitude * math.cos(w * t) / w, amplitude * math.sin(w * t)
        return d2e * u + 2 * de * v + e * a
    return acceleration
