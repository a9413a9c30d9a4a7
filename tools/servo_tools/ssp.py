"""SSP 1.0 packages of the servo system, generated from the FMUs' modelDescription.xml.

    servo-ssp OUT.ssp [--fmu-dir target/fmu] [--load RodLoad.fmu] [--preset NAME]
                  [--set inst.var=value ...]

The archive holds
  SystemStructure.ssd   components (plant, controller, optional load), their connectors with
                        types and units, the connections of design/fmus.md, the unit
                        definitions, and a default experiment;
  resources/<Model>.fmu the FMUs;
  resources/<inst>.ssv  one parameter set per component: every parameter of the FMU with its
                        start value from modelDescription.xml (or, with --preset, the
                        preset's value: servo_tools.presets), plus the overrides given;
                        bound to the component with ssd:ParameterBindings. All sets are
                        named PARAMETER_SET ("initial"): ecos applies SSV bindings only for
                        the set named at init, libcosim applies every binding.
A load FMU without units (PythonFMU writes none) gets its connectors' units from the
connected plant connectors.

``read_ssp`` is a small reader that returns the system in the form servo_tools.cosim runs
(``fmus, connections, start_values``), and ``validate_ssp`` checks the .ssd and .ssv files
against the SSP 1.0 XSDs that fmpy ships (fmpy/ssp/schema).
"""
from __future__ import annotations

import argparse
import os
import tempfile
import zipfile
from pathlib import Path

from fmpy import read_model_description
from lxml import etree

from . import presets as preset_sets
from .cli import add_system_arguments, report_problems, system_from_arguments
from .ssv import NS, read_ssv_tree, unit_element, xml_bytes
from .ssv import build_ssv as _build_ssv
from .ssv import q as _q

FMU_TYPE = "application/x-fmu-sharedlibrary"
# every component's SSV carries this set name: ecos applies SSV bindings only for the set
# named at init (EcosSimulation.init(parameter_set=PARAMETER_SET)); libcosim applies them all
PARAMETER_SET = "initial"


def _connectors(md):
    """(name, kind, type, unit) of the inputs and outputs of a model description."""
    out = []
    for v in md.modelVariables:
        if v.causality in ("input", "output"):
            out.append((v.name, v.causality, v.type, v.unit))
    return out


def _parameters(md):
    return [(v.name, v.type, v.start) for v in md.modelVariables
            if v.causality == "parameter" and v.start is not None]


def build_ssd(fmus: dict, connections, overrides=None, stop_time=5.0, name="servo",
              base=None):
    """The SystemStructure.ssd tree and the per-component SSV trees.
    fmus: {instance: fmu_path}; overrides: {instance: {parameter: value}}; base: {instance:
    {parameter: value}} that replace the start values before the overrides (a preset)."""
    merged = {inst: dict(vals) for inst, vals in (base or {}).items()}
    for inst, vals in (overrides or {}).items():
        merged.setdefault(inst, {}).update(vals)
    overrides = merged
    mds = {inst: read_model_description(os.fspath(p)) for inst, p in fmus.items()}
    # units: the FMU's own, else the connected partner's
    unit_of = {}
    for inst, md in mds.items():
        for cname, _, _, unit in _connectors(md):
            unit_of[(inst, cname)] = unit
    for src, sv, dst, dv in connections:
        a, b = unit_of.get((src, sv)), unit_of.get((dst, dv))
        if a is None and b is not None:
            unit_of[(src, sv)] = b
        if b is None and a is not None:
            unit_of[(dst, dv)] = a
    unit_defs = {}
    for md in mds.values():
        for u in md.unitDefinitions:
            unit_defs.setdefault(u.name, u)
    used_units = {u for u in unit_of.values() if u is not None}
    missing = used_units - set(unit_defs)
    if missing:
        raise ValueError(f"units without a definition in any modelDescription: {missing}")

    root = etree.Element(_q("ssd", "SystemStructureDescription"), nsmap=NS, version="1.0",
                         name=name, generationTool="servo-fmu servo_tools.ssp")
    system = etree.SubElement(root, _q("ssd", "System"), name=name,
                              description="hydraulic servo plant under the TVBLF controller")
    elements = etree.SubElement(system, _q("ssd", "Elements"))
    ssvs = {}
    for inst, md in mds.items():
        src = f"resources/{Path(fmus[inst]).name}"
        comp = etree.SubElement(elements, _q("ssd", "Component"), name=inst, type=FMU_TYPE,
                                source=src)
        conns = etree.SubElement(comp, _q("ssd", "Connectors"))
        for cname, kind, typ, _ in _connectors(md):
            c = etree.SubElement(conns, _q("ssd", "Connector"), name=cname, kind=kind)
            attrs = {}
            if typ == "Real" and unit_of.get((inst, cname)):
                attrs["unit"] = unit_of[(inst, cname)]
            etree.SubElement(c, _q("ssc", typ), **attrs)
        params = _parameters(md)
        unknown = set(overrides.get(inst, {})) - {p for p, _, _ in params}
        if unknown:
            raise KeyError(f"{inst} has no parameters {sorted(unknown)}")
        if params:
            ssvs[inst] = build_ssv(inst, params, overrides.get(inst, {}), md)
            pbs = etree.SubElement(comp, _q("ssd", "ParameterBindings"))
            etree.SubElement(pbs, _q("ssd", "ParameterBinding"), source=f"resources/{inst}.ssv")
    cs = etree.SubElement(system, _q("ssd", "Connections"))
    for src, sv, dst, dv in connections:
        etree.SubElement(cs, _q("ssd", "Connection"), startElement=src, startConnector=sv,
                         endElement=dst, endConnector=dv)
    if used_units:
        units = etree.SubElement(root, _q("ssd", "Units"))
        for uname in sorted(used_units):
            unit_element(units, uname, unit_defs[uname])
    etree.SubElement(root, _q("ssd", "DefaultExperiment"), startTime="0",
                     stopTime=repr(float(stop_time)))
    return root, ssvs


def build_ssv(inst, params, overrides, md):
    """The component's SSV tree: every parameter (name, type, start) at its start value
    unless overridden, as the set PARAMETER_SET."""
    values = []
    for pname, typ, start in params:
        values.append((pname, typ, overrides.get(pname, start)))
    return _build_ssv(values, md, PARAMETER_SET)


def write_ssp(out, fmus, connections, overrides=None, stop_time=5.0, preset=None):
    """Writes the .ssp archive; returns its path. ``preset``: a preset's parameter sets
    (servo_tools.presets) replace the FMUs' start values, per component, before the
    overrides."""
    out = Path(out)
    base = preset_sets.system_values(preset, fmus) if preset else None
    ssd, ssvs = build_ssd(fmus, connections, overrides, stop_time, base=base)
    out.parent.mkdir(parents=True, exist_ok=True)
    with zipfile.ZipFile(out, "w", zipfile.ZIP_DEFLATED) as z:
        z.writestr("SystemStructure.ssd", xml_bytes(ssd))
        for inst, tree in ssvs.items():
            z.writestr(f"resources/{inst}.ssv", xml_bytes(tree))
        for p in fmus.values():
            z.write(p, f"resources/{Path(p).name}")
    return out


def schema_dir():
    import fmpy
    return Path(fmpy.__file__).parent / "ssp" / "schema"


def validate_ssp(path):
    """Problems found by the SSP 1.0 XSDs in SystemStructure.ssd and every .ssv, plus
    references that the schemas cannot check (sources present, connections naming existing
    connectors); [] when none."""
    problems = []
    sd = schema_dir()
    schemas = {"ssd": etree.XMLSchema(etree.parse(str(sd / "SystemStructureDescription.xsd"))),
               "ssv": etree.XMLSchema(etree.parse(str(sd / "SystemStructureParameterValues.xsd")))}
    with zipfile.ZipFile(path) as z:
        names = set(z.namelist())
        if "SystemStructure.ssd" not in names:
            return ["no SystemStructure.ssd at the archive root"]
        ssd = etree.fromstring(z.read("SystemStructure.ssd"))
        if not schemas["ssd"].validate(ssd):
            problems += [f"SystemStructure.ssd: {e.message} (line {e.line})"
                         for e in schemas["ssd"].error_log]
        connectors = {}
        for comp in ssd.iterfind(".//ssd:Component", NS):
            if comp.get("source") not in names:
                problems.append(f"component {comp.get('name')}: {comp.get('source')} missing")
            connectors[comp.get("name")] = {c.get("name"): c.get("kind")
                                            for c in comp.iterfind("ssd:Connectors/ssd:Connector", NS)}
            for pb in comp.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
                src = pb.get("source")
                if src not in names:
                    problems.append(f"component {comp.get('name')}: {src} missing")
                    continue
                ssv = etree.fromstring(z.read(src))
                if not schemas["ssv"].validate(ssv):
                    problems += [f"{src}: {e.message} (line {e.line})"
                                 for e in schemas["ssv"].error_log]
        for c in ssd.iterfind(".//ssd:Connection", NS):
            for end, kind in (("start", "output"), ("end", "input")):
                el, cn = c.get(f"{end}Element"), c.get(f"{end}Connector")
                if connectors.get(el, {}).get(cn) != kind:
                    problems.append(f"connection {el}.{cn}: no {kind} connector of that name")
    return problems


def read_ssp(path, workdir=None):
    """The system in a .ssp as (fmus, connections, start_values) for servo_tools.cosim:
    FMUs extracted to workdir, connections by instance and connector name, start values
    from the components' SSV parameter bindings (typed as the SSV says)."""
    workdir = Path(workdir or tempfile.mkdtemp(prefix="ssp_"))
    with zipfile.ZipFile(path) as z:
        z.extractall(workdir)
    ssd = etree.parse(str(workdir / "SystemStructure.ssd")).getroot()
    fmus, start_values = {}, {}
    for comp in ssd.iterfind(".//ssd:Component", NS):
        inst = comp.get("name")
        if comp.get("type", FMU_TYPE) != FMU_TYPE:
            raise ValueError(f"{inst}: unsupported component type {comp.get('type')}")
        fmus[inst] = str(workdir / comp.get("source"))
        vals = {}
        for pb in comp.iterfind("ssd:ParameterBindings/ssd:ParameterBinding", NS):
            prefix = pb.get("prefix", "")
            ssv = etree.parse(str(workdir / pb.get("source"))).getroot()
            for name, value in read_ssv_tree(ssv).items():
                if prefix and name.startswith(prefix):
                    name = name[len(prefix):]
                vals[name] = value
        if vals:
            start_values[inst] = vals
    connections = [(c.get("startElement"), c.get("startConnector"), c.get("endElement"),
                    c.get("endConnector")) for c in ssd.iterfind(".//ssd:Connection", NS)]
    return fmus, connections, start_values


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out")
    add_system_arguments(ap)
    ap.add_argument("--stop-time", type=float, default=5.0)
    ap.add_argument("--preset", choices=preset_sets.PRESETS,
                    help="start from this preset's parameter sets (servo-preset list) instead "
                         "of the FMUs' start values")
    a = ap.parse_args(argv)
    fmus, conns, overrides = system_from_arguments(ap, a)
    try:
        path = write_ssp(a.out, fmus, conns, overrides, a.stop_time, preset=a.preset)
    except KeyError as e:
        ap.error(str(e))
    return report_problems(validate_ssp(path), path)
