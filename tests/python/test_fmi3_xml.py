"""The FMI 3.0 archives (build-fmu writes them into <out>3, target/fmu3 beside target/fmu)
as fmpy sees them, from their XML and zip layout (fmpy and the fixtures of conftest.py only):

- fmpy's validate_fmu finds no problems: the XML against the FMI 3.0 schema, the names
  under the structured naming convention, causality/variability/initial, start values,
  units, the ModelStructure (outputs, state derivatives, initial unknowns);
- read_model_description: FMI 3.0 with Model Exchange and Co-Simulation for the same
  modelIdentifier, the instantiationToken (the 2.0 twin's GUID where the 2.0 archive is not
  sized for a grid), the 2.0 variables with
  their value references (Real -> Float64, Integer -> Int32, Boolean -> Boolean), or as
  elements of a 3.0 array (at element 0's value reference, with its unit), the structural
  parameters (2.0 Integer rows) as UInt64 structuralParameter, time and one variable per
  event indicator, as many indicators as the 2.0 twin;
- the arrays (issue 13 item 3): the weights sized by the grid's structural parameters, so
  the default grid 1 x 1 x 1 has the paper's three weight states, the gains of 3;
- the binaries under FMI 3.0 platform tuples, the same library bytes as the 2.0 archive's.

Simulating the 3.0 archives: test_fmi3.py."""
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.validation import validate_fmu

from conftest import FMU3_DIR
from servo_tools.models import MODELS

TYPES = {"Real": "Float64", "Integer": "Int32", "Boolean": "Boolean"}
TUPLES = {"linux64": "x86_64-linux", "win64": "x86_64-windows"}
# continuous states of the 3.0 description at the default configuration: the plant's five,
# one weight per network at the default grid 1 x 1 x 1
STATES3 = {"HydraulicServo": 5, "TvblfController": 3, "ServoLoop": 8, "PaperExample": 8}
GRID = ["net.grid1", "net.grid2", "net.grid3"]
CONTROLLERS = [m for m in MODELS if m != "HydraulicServo"]


def array_of(v2, arrays):
    """The 3.0 array a 2.0 variable is an element of: the one with the largest value
    reference not above the variable's, whose name the element's name extends
    (gain.gamma2 of gain.gamma, der(weights.W1[2]) of der(weights.W1)); None if none."""
    below = [a for a in arrays if a.valueReference <= v2.valueReference]
    if not below:
        return None
    a = max(below, key=lambda a: a.valueReference)
    return a if v2.name.startswith(a.name.rstrip(")")) else None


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
    if model in CONTROLLERS:
        # the FMI 2.0 archive is sized for its grid and has a GUID of its own, which
        # carries the grid (1 x 1 x 1) in its last nine hex digits
        assert md3.instantiationToken != md2.guid and md2.guid.endswith("001001001}")
    else:
        assert md3.instantiationToken == md2.guid
    assert md3.numberOfEventIndicators == md2.numberOfEventIndicators
    v3 = {v.name: v for v in md3.modelVariables}
    assert len(v3) == len(md3.modelVariables), "unique names"
    assert len({v.valueReference for v in md3.modelVariables}) == len(md3.modelVariables)
    arrays = [v for v in md3.modelVariables if v.dimensions]
    # every 2.0 variable is a 3.0 variable (name, value reference, type, unit) or an element
    # of a 3.0 array; a 3.0 variable that is no 2.0 one is an array, time or an indicator
    containers = {}
    for v in md2.modelVariables:
        w = v3.get(v.name)
        if w is not None and not w.dimensions:
            assert w.valueReference == v.valueReference, v.name
            if w.causality == "structuralParameter":
                assert (v.type, v.causality, w.type) == ("Integer", "parameter", "UInt64"), v.name
                assert (w.variability, w.start) == (v.variability, v.start), v.name
            else:
                assert (w.type, w.causality, w.variability) == \
                    (TYPES[v.type], v.causality, v.variability), v.name
                assert (w.start, w.unit, w.min, w.max) == (v.start, v.unit, v.min, v.max), v.name
                if v.derivative is not None:
                    assert w.derivative.name == v.derivative.name, v.name
            containers[v.name] = w
            continue
        a = array_of(v, arrays)
        assert a is not None, f"{v.name} is neither a 3.0 variable nor an array element"
        k = v.valueReference - a.valueReference
        assert (a.type, a.causality, a.variability) == \
            (TYPES[v.type], v.causality, v.variability), v.name
        assert (a.unit, a.displayUnit, a.min, a.max) == (v.unit, v.displayUnit, v.min, v.max), \
            v.name
        size = int(np.prod(a.shape))
        if a.start is not None:
            starts = a.start.split()
            assert len(starts) == size, a.name
            if k < size:
                assert starts[k] == v.start, v.name
        else:
            assert v.start is None, v.name
        if v.derivative is not None:
            assert array_of(v.derivative, arrays) is a.derivative, v.name
        containers[v.name] = a
    for a in arrays:
        # element 0 is the 2.0 row at the array's value reference, with its unit
        e0 = [v for v in md2.modelVariables if v.valueReference == a.valueReference]
        assert len(e0) == 1 and containers[e0[0].name] is a, a.name
        assert a.unit == e0[0].unit, a.name
    added = {id(w) for w in containers.values()}
    assert len(md3.modelVariables) == len(added) + 1 + md2.numberOfEventIndicators
    # the structural parameters: UInt64 structuralParameter, each sizing an array
    structural = [v for v in md3.modelVariables if v.causality == "structuralParameter"]
    assert all(v.type == "UInt64" and v.variability == "fixed" for v in structural)
    assert [v.name for v in structural] == ([] if model == "HydraulicServo" else GRID)
    # the variables 3.0 adds, after the 2.0 ones
    # (after every row of the model's full table: the 2.0 archive of a model with networks
    # lists only the weight rows of its grid)
    n = v3["time"].valueReference
    assert n > max(v.valueReference for v in md2.modelVariables)
    if model not in CONTROLLERS:
        assert n == len(md2.modelVariables)
    time = v3["time"]
    assert (time.causality, time.variability) == ("independent", "continuous")
    indicators = [u.variable for u in md3.eventIndicators]
    assert [v.valueReference for v in indicators] == \
        list(range(n + 1, n + 1 + md2.numberOfEventIndicators))
    assert all(v.type == "Float64" and v.causality == "local" for v in indicators)
    # the ModelStructure names the same variables as the 2.0 one, an array once
    def once(unknowns):
        out = []
        for u in unknowns:
            c = containers[u.variable.name].name
            if c not in out:
                out.append(c)
        return out
    assert [u.variable.name for u in md3.outputs] == once(md2.outputs)
    assert [u.variable.name for u in md3.derivatives] == once(md2.derivatives)
    assert sorted(u.variable.name for u in md3.initialUnknowns) == \
        sorted(once(md2.initialUnknowns))


@pytest.mark.parametrize("model", MODELS)
def test_states_at_the_default_grid(fmu3_path, fmu_path, model):
    md3 = read_model_description(fmu3_path(model))
    assert md3.numberOfContinuousStates == STATES3[model]
    md2 = read_model_description(fmu_path(model))
    # the default FMI 2.0 archive is sized for the default grid: the same states
    assert md2.numberOfContinuousStates == STATES3[model]


@pytest.mark.parametrize("model", CONTROLLERS)
def test_arrays_and_structural_parameters(fmu3_path, model):
    md3 = read_model_description(fmu3_path(model))
    v3 = {v.name: v for v in md3.modelVariables}
    assert v3["gain.gamma"].shape == (3,)
    assert [d.start for d in v3["gain.gamma"].dimensions] == [3]
    for i in (1, 2, 3):
        w = v3[f"weights.W{i}"]
        assert w.shape == (1, 1, 1)
        assert [d.variable.name for d in w.dimensions] == GRID
        assert all(d.variable.type == "UInt64" and d.variable.causality == "structuralParameter"
                   for d in w.dimensions)
        assert v3[f"der(weights.W{i})"].derivative is w
        assert v3[f"der(weights.W{i})"].shape == (1, 1, 1)
    for gone in ("weights.W1[1]", "weights.W1[2]", "der(weights.W1[2])", "gain.gamma2"):
        assert gone not in v3
    # the UInt64 bounds (fmpy reads min and max of Float and Int types only)
    with zipfile.ZipFile(fmu3_path(model)) as z:
        root = ET.fromstring(z.read("modelDescription.xml"))
    for name in GRID:
        (e,) = root.findall(f"ModelVariables/UInt64[@name='{name}']")
        assert (e.get("start"), e.get("min"), e.get("max")) == ("1", "1", "256"), name
        assert e.get("causality") == "structuralParameter"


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
