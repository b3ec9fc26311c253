"""The FST load options: dialect="fst" (--dialect fst) and float32=True (--float32).

The numbers are worked out by hand: X' = -K*X from X(0) = 1. FST's default
driver, EUDRIV, is Euler, so with DELT = 1 X(1) = 1 - K exactly; CSMP III's
default RKS gives about exp(-K) instead. Under float32 every REAL is an IEEE
single, so X(1) is the single nearest to 1 - single(0.1), which numpy's
float32 arithmetic computes independently.
"""

import pickle

import numpy
import pytest

import intgrl

# No FST-only card: named .csmp, it reads as CSMP III unless dialect="fst".
DECAY = """\
TITLE DECAY
INCON XI=1.
PARAM K=0.1
DYNAMIC
X = INTGRL(XI, RX)
RX = -K*X
TIMER FINTIM=2., DELT=1., PRDEL=1.
PRINT X
END
STOP
"""


def x_at_1(model):
    r = model.run()
    k = list(r.time).index(1.0)
    return r["X"][k]


def test_dialect_fst_forces_fst_s_euler_driver():
    assert x_at_1(intgrl.loads("decay.csmp", DECAY, dialect="fst")) == 1.0 - 0.1
    csmp = x_at_1(intgrl.loads("decay.csmp", DECAY))
    assert csmp == pytest.approx(numpy.exp(-0.1), rel=1e-6)


def test_a_fst_file_is_fst_without_the_option():
    assert x_at_1(intgrl.loads("decay.fst", DECAY)) == 1.0 - 0.1


def test_float32_rounds_reals_to_single():
    single = numpy.float32(1.0) - numpy.float32(0.1) * numpy.float32(1.0)
    m = intgrl.loads("decay.fst", DECAY, float32=True)
    assert x_at_1(m) == float(single)
    assert x_at_1(intgrl.loads("decay.fst", DECAY)) == 0.9


def test_the_options_travel_with_a_pickled_model():
    m = intgrl.loads("decay.csmp", DECAY, dialect="fst", float32=True)
    again = pickle.loads(pickle.dumps(m))
    assert x_at_1(again) == x_at_1(m) == float(numpy.float32(1.0) - numpy.float32(0.1))


def test_option_mistakes_are_value_errors():
    with pytest.raises(ValueError, match="did you mean 'fst'"):
        intgrl.loads("decay.csmp", DECAY, dialect="fsst")
    with pytest.raises(ValueError, match="choose one"):
        intgrl.loads("decay.csmp", DECAY, ibm_float=True, float32=True)
