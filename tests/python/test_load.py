"""Loading: parameters, warnings, errors with their locations, bad options."""

import pytest

import intgrl
from conftest import FAMILY, SINE


def test_import_and_help_are_useful():
    doc = intgrl.__doc__
    for name in ("load", "loads", "run", "sweep", "IntgrlError", "to_pandas"):
        assert name in doc
    for f in (intgrl.load, intgrl.loads, intgrl.Model.run, intgrl.Model.sweep, intgrl.Result.to_pandas):
        assert f.__doc__ and len(f.__doc__) > 40


def test_parameters_are_the_listings_values(sine_model):
    p = sine_model.parameters
    # The PARAM and CONST cards of appendix_b_sine.csmp, and its CONTRL card.
    assert p["K1"] == 15.0 and p["G1"] == 500.0 and p["MU"] == 0.3 and p["IM"] == 0.0037
    assert p["FINTIM"] == 1.0 and p["DELT"] == 0.0001
    assert sine_model.name == str(SINE)
    assert sine_model.planned_runs == 1


def test_loads_from_a_string():
    m = intgrl.loads("family.csmp", FAMILY)
    assert m.parameters["K"] == 1.0  # the first run's value
    assert m.planned_runs == 2


def test_error_has_code_and_location():
    text = "TITLE BAD\nY = INTGRL(0.0, K\nTIMER FINTIM=1.0, DELT=0.1\nPRINT Y\nEND\nSTOP\n"
    with pytest.raises(intgrl.IntgrlError) as info:
        intgrl.loads("bad.csmp", text)
    errors = [d for d in info.value.diagnostics if d.severity == "error"]
    assert errors, info.value.diagnostics
    d = errors[0]
    assert d.file == "bad.csmp" and d.line == 2 and d.column > 1
    assert d.code.startswith("E")
    # str() is the command line's text: file:line:column, the source line, a caret.
    assert "bad.csmp:2:" in str(info.value) and "^" in str(info.value)


def test_misspelled_name_in_set_is_named_with_a_suggestion(sine_model):
    with pytest.raises(intgrl.IntgrlError) as info:
        sine_model.run(set={"K11": 30})
    text = str(info.value)
    assert "K11 is not a name" in text and "did you mean K1" in text
    assert info.value.diagnostics[0].severity == "error"


def test_unknown_method_is_an_error(sine_model):
    with pytest.raises(intgrl.IntgrlError) as info:
        sine_model.run(method="RK4X")
    assert "RK4X" in str(info.value)


def test_unreadable_file():
    with pytest.raises(intgrl.IntgrlError) as info:
        intgrl.load("/nonexistent/listing.csmp")
    assert "cannot read" in str(info.value)


def test_bad_option_values_suggest():
    with pytest.raises(ValueError, match="dslvs"):
        intgrl.load(SINE, dialect="dslv")
    with pytest.raises(KeyError, match="THCOM"):
        intgrl.load(SINE).run(vars=["THCOMM"])


def test_warnings_are_data():
    # A variable that is computed but never used draws no error; a listing
    # that loads has warnings only, each a Diagnostic.
    m = intgrl.load(SINE)
    for d in m.diagnostics:
        assert isinstance(d, intgrl.Diagnostic) and d.severity in ("warning", "note")


def test_model_pickles_as_its_text():
    import pickle

    m = intgrl.loads("family.csmp", FAMILY)
    again = pickle.loads(pickle.dumps(m))
    assert again.parameters == m.parameters and again.name == "family.csmp"
