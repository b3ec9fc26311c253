"""Numbers against the thesis (J. Chan, shared/seeds/000_4fa54f09cbbcdc10.txt):
Figs. 4.23 and 4.24 print the maximum tracking error max |THCOM - TH| of the
model-reference (predictor-corrector) control, sine input, on the PRINT grid
of 0.01 s, to five decimals: 0.09086 rad for K1 = G1 = 30 and 0.02417 rad for
K1 = 30 with the listing's G1 = 500."""

import numpy as np
import pytest


def max_print_error(r):
    on_grid = r.print_points
    return float(np.max(np.abs(r["THCOM"][on_grid] - r["TH"][on_grid])))


def test_fig_4_24_max_error_is_the_printed_digits(sine_model):
    # K1 = 30 with the listing's G1 = 500: 0.024167 rounds to the printed 0.02417.
    r = sine_model.run(set={"K1": 30})
    assert round(max_print_error(r), 5) == 0.02417


def test_fig_4_23_max_error_is_within_two_units_of_the_last_printed_digit(sine_model):
    # K1 = G1 = 30: the thesis prints 0.09086; intgrl (and the independent
    # simulation of tests/reference/, README's table) give 0.090876, 1.6 units
    # of the fifth decimal above it.
    r = sine_model.run(set={"K1": 30, "G1": 30})
    assert abs(max_print_error(r) - 0.09086) <= 2e-5


def test_print_grid_is_every_hundredth(sine_model):
    r = sine_model.run(set={"K1": 30})
    t = r.time[r.print_points]
    # PRINT 0.010 over FINTIM = 1.0: 101 rows, 0, 0.01, ..., 1.0.
    assert len(t) == 101
    assert np.allclose(t, np.arange(101) * 0.01, atol=1e-12)
    # SAVE 0.001: 1001 output points in all.
    assert len(r.time) == 1001


def test_arrays_are_float64_and_share_no_copy(sine_model):
    r = sine_model.run(set={"K1": 30})
    th = r["TH"]
    assert th.dtype == np.float64 and th.shape == r.time.shape
    # The array is a view of the engine's column (its base owns it), not a copy.
    assert th.base is not None and not th.flags.owndata
    assert not th.flags.writeable
