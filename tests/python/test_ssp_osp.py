"""System packages generated from the FMUs' modelDescription.xml: an SSP 1.0 archive
(servo_tools.ssp) and an OspSystemStructure.xml (servo_tools.osp). Both are validated against
their schemas (SSP 1.0 XSDs shipped with fmpy; libcosim's own OSP XSD, read from the
installed libcosimc) and run: the SSP by our reader over fmpy, by libcosim and by ecos; the
OSP file by libcosim."""
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import read_model_description
from fmpy.ssp.ssd import read_ssd
from lxml import etree

from servo_tools import osp, ssp

from _system import H, assert_constraints_kept, build_load_fmu, cosim

N_SHORT = 5000  # 0.5 s
# an override that must reach the controller in every reader: a wider position barrier
OVERRIDES = {"controller": {"constraint.c1": 0.03}, "load": {"k": 1.0e4, "c": 100.0}}
REC = [("plant", "x"), ("controller", "u"), ("controller", "ka1"), ("controller", "z1"),
       ("controller", "z2"), ("controller", "z3"), ("controller", "ka2"),
       ("controller", "ka3"), ("controller", "constraints_ok"), ("load", "F_load")]


@pytest.fixture(scope="module")
def load_fmu(tmp_path_factory):
    return build_load_fmu(tmp_path_factory.mktemp("load"))


@pytest.fixture(scope="module")
def system(fmu_dir, load_fmu):
    return cosim.servo_system(fmu_dir, load_fmu)


@pytest.fixture(scope="module")
def ssp_file(system, tmp_path_factory):
    return ssp.write_ssp(tmp_path_factory.mktemp("ssp") / "servo.ssp", *system, OVERRIDES)


@pytest.fixture(scope="module")
def osp_file(system, tmp_path_factory):
    return osp.write_osp(tmp_path_factory.mktemp("osp"), *system, step=H,
                         start_values=OVERRIDES, copy=True)


@pytest.fixture(scope="module")
def python_run(system):
    return cosim.run_python(*system, H, N_SHORT, REC, start_values=OVERRIDES)


def _md_units(path):
    return {v.name: v.unit for v in read_model_description(str(path)).modelVariables}


# --- SSP ------------------------------------------------------------------------------

def test_ssp_validates_against_the_ssp_schemas(ssp_file):
    assert ssp.validate_ssp(ssp_file) == []
    # fmpy's own SSP reader (it validates with the same XSDs) accepts it too
    ssd = read_ssd(str(ssp_file), validate=True)
    assert [e.name for e in ssd.system.elements] == ["plant", "controller", "load"]


def test_ssp_validation_can_fail(ssp_file, tmp_path):
    with zipfile.ZipFile(ssp_file) as z:
        files = {n: z.read(n) for n in z.namelist()}
    ssd = etree.fromstring(files["SystemStructure.ssd"])
    conn = ssd.find(".//ssd:Connection", ssp.NS)
    conn.set("endConnector", "no_such_input")
    del ssd.find(".//ssd:Component", ssp.NS).attrib["name"]   # required by the XSD
    broken = tmp_path / "broken.ssp"
    with zipfile.ZipFile(broken, "w") as z:
        for n, b in files.items():
            z.writestr(n, etree.tostring(ssd) if n == "SystemStructure.ssd" else b)
    problems = ssp.validate_ssp(broken)
    assert any("name" in p and "required" in p for p in problems), problems
    assert any("no_such_input" in p for p in problems), problems


def test_ssp_content_follows_the_model_descriptions(ssp_file, system):
    fmus, conns = system
    with zipfile.ZipFile(ssp_file) as z:
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        for inst, path in fmus.items():
            # the FMUs themselves, unchanged, under resources/
            assert z.read(f"resources/{Path(path).name}") == Path(path).read_bytes()
        ssvs = {inst: etree.fromstring(z.read(f"resources/{inst}.ssv")) for inst in fmus}
    comps = {c.get("name"): c for c in ssd.iterfind(".//ssd:Component", ssp.NS)}
    assert set(comps) == set(fmus)
    for inst, path in fmus.items():
        md = read_model_description(str(path))
        io = {v.name: v for v in md.modelVariables if v.causality in ("input", "output")}
        got = {c.get("name"): c for c in comps[inst].iterfind("ssd:Connectors/ssd:Connector",
                                                               ssp.NS)}
        assert set(got) == set(io)
        for name, v in io.items():
            assert got[name].get("kind") == v.causality
            typed = got[name][0]
            assert etree.QName(typed).localname == v.type
            if v.unit:
                assert typed.get("unit") == v.unit, (inst, name)
        # parameter values: every parameter, at its start value unless overridden
        params = {p.get("name"): p[0].get("value")
                  for p in ssvs[inst].iterfind(".//ssv:Parameter", ssp.NS)}
        for v in md.modelVariables:
            if v.causality == "parameter":
                want = OVERRIDES.get(inst, {}).get(v.name, v.start)
                if v.type == "Real":
                    assert float(params[v.name]) == float(want), (inst, v.name)
                else:
                    assert params[v.name].lower() == str(want).lower(), (inst, v.name)
    # units on the load's connectors (PythonFMU writes none) come from the plant's
    load = {c.get("name"): c[0].get("unit")
            for c in comps["load"].iterfind("ssd:Connectors/ssd:Connector", ssp.NS)}
    plant_units = _md_units(fmus["plant"])
    assert load["x"] == plant_units["x"] == "m"
    assert load["v"] == plant_units["v"]
    assert load["F_load"] == plant_units["F_load"] == "N"
    # connections as design/fmus.md has them, each unit-consistent
    got_conns = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                  c.get("endConnector")) for c in ssd.iterfind(".//ssd:Connection", ssp.NS)]
    assert got_conns == conns
    unit = {(inst, c.get("name")): c[0].get("unit") for inst, comp in comps.items()
            for c in comp.iterfind("ssd:Connectors/ssd:Connector", ssp.NS)}
    for src, sv, dst, dv in got_conns:
        assert unit[(src, sv)] == unit[(dst, dv)], (src, sv, dst, dv)
    # every unit used is defined with its SI base-unit exponents
    defined = {u.get("name"): u[0].attrib for u in ssd.iterfind("ssd:Units/ssc:Unit", ssp.NS)}
    assert {u for u in unit.values() if u} <= set(defined)
    assert defined["m/s2"] == {"m": "1", "s": "-2"}
    assert defined["N"] == {"kg": "1", "m": "1", "s": "-2"}


def test_ssp_without_the_load_is_plant_and_controller(fmu_dir, tmp_path):
    fmus, conns = cosim.servo_system(fmu_dir)
    path = ssp.write_ssp(tmp_path / "servo.ssp", fmus, conns)
    assert ssp.validate_ssp(path) == []
    f, c, sv = ssp.read_ssp(path, tmp_path / "x")
    assert set(f) == {"plant", "controller"} and c == conns


def test_ssp_runs_in_three_readers(ssp_file, python_run, tmp_path):
    """Our reader (fmpy FMU2Slave master), libcosim and ecos all load the same archive and
    produce the same run (libcosim = the pre-transfer view, ecos = the post-transfer view,
    see test_masters.py); the SSV values reached the FMUs (k_a1 carries the new c1) and
    the constraints hold."""
    fmus, conns, sv = ssp.read_ssp(ssp_file, tmp_path / "ssp")
    assert sv["controller"]["constraint.c1"] == 0.03 and sv["load"]["k"] == 1.0e4
    own = cosim.run_python(fmus, conns, H, N_SHORT, REC, start_values=sv)
    lc = cosim.run_libcosim_file(ssp_file, fmus, H, N_SHORT, REC, kind="ssp")
    ec = cosim.run_ecos_ssp(ssp_file, fmus, H, N_SHORT, REC, parameter_set=ssp.PARAMETER_SET)
    ref = python_run
    for res, view, what in ((own, ref.values, "own"), (lc, ref.values, "libcosim"),
                            (ec, ref.post, "ecos")):
        for key in REC:
            scale = max(np.max(np.abs(view[key])), 1e-300)
            dev = np.max(np.abs(res[key] - view[key])) / scale
            assert dev < 1e-9, (what, key, dev)
        assert_constraints_kept(res, what=f"SSP in {what}")
    # k_a1 = c1 + a1 sin(w t) - D1 with c1 = 0.03 instead of the FMU's start value
    start = {v.name: float(v.start) for v in read_model_description(fmus["controller"]).modelVariables
             if v.name.startswith("constraint.")}
    a1, d1 = start["constraint.a1"], start["constraint.D1"]
    assert start["constraint.c1"] != 0.03
    for res in (own, lc, ec):
        ka1 = res[("controller", "ka1")]
        assert np.min(ka1) >= 0.03 - a1 - d1 - 1e-12
        assert np.min(ka1) > start["constraint.c1"] + a1 - d1  # above any default value


# --- OSP ------------------------------------------------------------------------------

def test_osp_validates_against_libcosims_schema(osp_file):
    assert osp.validate_osp(osp_file) == []


def test_osp_validation_can_fail(osp_file, tmp_path):
    doc = etree.parse(str(osp_file))
    root = doc.getroot()
    root.set("version", "0.2")                       # fixed="0.1" in the schema
    sim = root.find(f"{{{osp.NS}}}Simulators/{{{osp.NS}}}Simulator")
    del sim.attrib["source"]                          # required
    bad = tmp_path / "OspSystemStructure.xml"
    doc.write(str(bad))
    problems = osp.validate_osp(bad)
    assert any("source" in p for p in problems) and any("version" in p for p in problems), problems


def test_osp_names_are_checked_when_generated(system, tmp_path):
    fmus, conns = system
    with pytest.raises(KeyError):
        osp.write_osp(tmp_path, fmus, conns + [("plant", "x", "controller", "no_such")])
    with pytest.raises(KeyError):   # an output is not an input
        osp.write_osp(tmp_path, fmus, [("plant", "x", "controller", "u")])


def test_osp_runs_in_libcosim(osp_file, system, python_run):
    fmus, _ = system
    res = cosim.run_libcosim_file(osp_file, fmus, H, N_SHORT, REC, kind="osp")
    np.testing.assert_allclose(res.time, H * np.arange(1, N_SHORT + 1), atol=1e-12)
    for key in REC:
        scale = max(np.max(np.abs(python_run[key])), 1e-300)
        assert np.max(np.abs(res[key] - python_run[key])) / scale < 1e-9, key
    assert_constraints_kept(res, what="OSP in libcosim")
