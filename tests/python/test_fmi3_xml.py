"""The FMI 3.0 archives (build-fmu writes them into <out>3, target/fmu3 beside target/fmu)
as fmpy sees them, from their XML and zip layout (fmpy and the fixtures of conftest.py only):

- fmpy's validate_fmu finds no problems: the XML against the FMI 3.0 schema, the names
  under the structured naming convention, causality/variability/initial, start values,
  units, the ModelStructure (outputs, state derivatives, initial unknowns);
- read_model_description: FMI 3.0 with Model Exchange and Co-Simulation for the same
  modelIdentifier, the instantiationToken the 2.0 twin has as GUID, the 2.0 variables with
  their value references (Real -> Float64, Integer -> Int32, Boolean -> Boolean), time and
  one variable per event indicator, as many states and indicators as the 2.0 twin;
- the binaries under FMI 3.0 platform tuples, the same library bytes as the 2.0 archive's.

Simulating the 3.0 archives: test_fmi3.py."""
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import FMU3_DIR
from servo_tools.models import MODELS

TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
TUPLES = {"linux64": "x86_64-linux", "win64": "x86_64-windows"}


@pytest.mark.parametrize("model", MODELS)
def test_validate_fmu_finds_no_problems(fmu3_path, model):
    assert validate_fmu(fmu3_path(model)) == []


@pytest.mark.parametrize("model", MODELS)
def test_fmi3_description_matches_its_2_0_twin(fmu3_path, fmu_path, model):
    md3 = read_model_description(fmu3_path(model))
    md2 = read_model_description(fmu_path(model))
    assert md3.fmiVersion == "3.0"
    assert md3.modelExchange.modelIdentifier == model
    assert md3.coSimulation.modelIdentifier == model
    assert md3.coSimulation.hasEventMode and md3.coSimulation.mightReturnEarlyFromDoStep
    assert md3.instantiationToken == md2.guid
    assert md3.numberOfContinuousStates == md2.numberOfContinuousStates > 0
    assert md3.numberOfEventIndicators == md2.numberOfEventIndicators
    assert len(md3.modelVariables) == len(md2.modelVariables) + 1 + md2.numberOfEventIndicators
    v3 = {v.name: v for v in md3.modelVariables}
    assert len(v3) == len(md3.modelVariables), "unique names"
    assert len({v.valueReference for v in md3.modelVariables}) == len(md3.modelVariables)
    for v in md2.modelVariables:
        w = v3[v.name]
        assert (w.valueReference, w.type, w.causality, w.variability) == \
            (v.valueReference, TYPES[v.type], v.causality, v.variability), v.name
        assert (w.start, w.unit, w.min, w.max) == (v.start, v.unit, v.min, v.max), v.name
        if v.derivative is not None:
            assert w.derivative.name == v.derivative.name, v.name
    # the variables 3.0 adds, after the 2.0 ones
    n = len(md2.modelVariables)
    time = v3["time"]
    assert (time.valueReference, time.causality, time.variability) == (n, "independent", "continuous")
    indicators = [u.variable for u in md3.eventIndicators]
    assert [v.valueReference for v in indicators] == \
        list(range(n + 1, n + 1 + md2.numberOfEventIndicators))
    assert all(v.type == "Float64" and v.causality == "local" for v in indicators)
    # the ModelStructure names the same variables as the 2.0 one
    assert [u.variable.name for u in md3.outputs] == [u.variable.name for u in md2.outputs]
    assert [u.variable.name for u in md3.derivatives] == [u.variable.name for u in md2.derivatives]
    assert {u.variable.name for u in md3.initialUnknowns} == \
        {u.variable.name for u in md2.initialUnknowns}


@pytest.mark.parametrize("model", MODELS)
def test_binaries_under_platform_tuples(fmu3_path, fmu_path, model):
    with zipfile.ZipFile(fmu3_path(model)) as z3, zipfile.ZipFile(fmu_path(model)) as z2:
        names = z3.namelist()
        bins = [n for n in names if n.startswith("binaries/")]
        assert f"binaries/x86_64-linux/{model}.so" in bins
        assert all(n.split("/")[1] in ("x86_64-linux", "x86_64-windows", "aarch64-linux")
                   for n in bins), bins
        # the same library files as the 2.0 archive's (one library exports both APIs)
        for folder, tuple_ in TUPLES.items():
            ext = "so" if folder == "linux64" else "dll"
            old = f"binaries/{folder}/{model}.{ext}"
            if old in z2.namelist():
                assert z3.read(f"binaries/{tuple_}/{model}.{ext}") == z2.read(old), old
        assert "documentation/index.html" in names
        assert "terminalsAndIcons/icon.png" in names and "model.png" not in names
        assert b'fmiVersion="3.0"' in z3.read("modelDescription.xml")
