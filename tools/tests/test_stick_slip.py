"""The stick-slip drops of a friction-force record (edemgen.analysis.stick_slip) on records
whose drops are known."""
import numpy as np
import pytest

from edemgen.analysis import stick_slip


def sawtooth(drops, rise=10):
    """A force that builds up linearly by 1 over `rise` samples and falls by each of `drops`,
    every fall spread over three samples (a slip the record samples over several rows)."""
    force, level = [0.0], 0.0
    for size in drops:
        for _ in range(rise):
            level += 1.0 / rise
            force.append(level)
        for _ in range(3):
            level -= size / 3
            force.append(level)
    return np.array(force)


def test_a_fall_over_several_samples_is_one_drop_of_its_whole_size():
    force = sawtooth([0.5, 0.3, 0.8])
    found = stick_slip.drops(force, 0.1)
    assert [size for _, _, size in found] == pytest.approx([0.5, 0.3, 0.8])
    for start, end, _ in found:    # from a local maximum to the trough it falls to
        assert force[start] == force[start - 1:start + 2].max()
        assert end - start == 3


def test_drops_below_the_threshold_are_left_out_and_sizes_are_shares_of_the_peak():
    force = sawtooth([0.5, 0.05, 0.4])
    peak = force.max()
    sizes = stick_slip.drop_sizes(force, 0.1)
    assert sizes == pytest.approx([0.5 / peak, 0.4 / peak])


def test_a_record_that_ends_falling_counts_its_last_drop_and_a_rising_one_has_none():
    force = np.r_[np.linspace(0.0, 1.0, 11), np.linspace(0.9, 0.2, 8)]
    assert stick_slip.drop_sizes(force, 0.1) == pytest.approx([0.8])
    assert stick_slip.drop_sizes(np.linspace(0.0, 1.0, 20), 0.1) == []
    assert stick_slip.drop_sizes(np.zeros(5), 0.1) == []


def test_a_small_rebound_or_a_repeated_value_within_a_fall_does_not_split_it():
    # a fall of 0.6 from 1.0 with a rebound of 0.05 and a repeated sample inside it, then a rise
    force = np.array([0.0, 0.5, 1.0, 0.8, 0.85, 0.6, 0.6, 0.4, 0.7, 1.0])
    found = stick_slip.drops(force, 0.1)
    assert [(start, end) for start, end, _ in found] == [(2, 7)]
    assert found[0][2] == pytest.approx(0.6)
    # a rebound larger than the threshold ends the fall: two drops
    force = np.array([0.0, 1.0, 0.8, 0.97, 0.5, 0.9])
    assert [size for _, _, size in stick_slip.drops(force, 0.15)] == pytest.approx([0.2, 0.47])
