"""OspSystemStructure.xml for libcosim (CosimExecution.from_osp_config_file), generated from
the FMUs' modelDescription.xml.

    servo-osp OUT_DIR [--fmu-dir target/fmu] [--load RodLoad.fmu] [--copy]
                  [--step 1e-4] [--set inst.var=value ...]

Writes OUT_DIR/OspSystemStructure.xml with the simulators (source = the FMU, relative to
OUT_DIR; with --copy the FMUs are copied next to it), the fixed-step algorithm at the given
base step, initial values for the overrides (typed from modelDescription.xml) and one
VariableConnection per connection of design/fmus.md. Every name is checked against the
FMUs before writing.

``osp_schema()`` returns libcosim's own XSD for this format, read from the libcosimc library
that libcosimpy installs (libcosim embeds it to validate on load); ``validate_osp`` checks
a file against it.
"""
from __future__ import annotations

import argparse
import os
import re
import shutil
from pathlib import Path

from lxml import etree

from . import cosim
from .cli import add_system_arguments, report_problems, system_from_arguments

NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"


def _q(tag):
    return f"{{{NS}}}{tag}"


def build_osp(fmus, connections, out_dir, step=1e-4, start_values=None, end_time=None):
    out_dir = Path(out_dir)
    root = etree.Element(_q("OspSystemStructure"), nsmap={None: NS}, version="0.1")
    etree.SubElement(root, _q("StartTime")).text = "0.0"
    if end_time is not None:
        etree.SubElement(root, _q("EndTime")).text = repr(float(end_time))
    etree.SubElement(root, _q("BaseStepSize")).text = repr(float(step))
    etree.SubElement(root, _q("Algorithm")).text = "fixedStep"
    sims = etree.SubElement(root, _q("Simulators"))
    for inst, path in fmus.items():
        rel = os.path.relpath(Path(path).resolve(), out_dir.resolve())
        sim = etree.SubElement(sims, _q("Simulator"), name=inst, source=Path(rel).as_posix(),
                               stepSize=repr(float(step)))
        vals = (start_values or {}).get(inst, {})
        if vals:
            ivs = etree.SubElement(sim, _q("InitialValues"))
            for name, value in vals.items():
                var = cosim.variables(path).get(name)
                if var is None:
                    raise KeyError(f"{inst} has no variable {name!r}")
                iv = etree.SubElement(ivs, _q("InitialValue"), variable=name)
                text = {"Real": lambda v: repr(float(v)), "Integer": lambda v: str(int(v)),
                        "Boolean": lambda v: "true" if v else "false",
                        "String": str}[var.type](value)
                etree.SubElement(iv, _q(var.type), value=text)
    conns = etree.SubElement(root, _q("Connections"))
    for src, sv, dst, dv in connections:
        for inst, name, causality in ((src, sv, "output"), (dst, dv, "input")):
            var = cosim.variables(fmus[inst]).get(name)
            if var is None or var.causality != causality:
                raise KeyError(f"{inst}.{name} is not an {causality}")
        vc = etree.SubElement(conns, _q("VariableConnection"))
        etree.SubElement(vc, _q("Variable"), simulator=src, name=sv)
        etree.SubElement(vc, _q("Variable"), simulator=dst, name=dv)
    return root


def write_osp(out_dir, fmus, connections, step=1e-4, start_values=None, copy=False,
              end_time=None):
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    if copy:
        copied = {}
        for inst, p in fmus.items():
            dst = out_dir / Path(p).name
            if Path(p).resolve() != dst.resolve():
                shutil.copyfile(p, dst)
            copied[inst] = str(dst)
        fmus = copied
    root = build_osp(fmus, connections, out_dir, step, start_values, end_time)
    path = out_dir / "OspSystemStructure.xml"
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="UTF-8",
                                    pretty_print=True))
    return path


def osp_schema():
    """libcosim's OspSystemStructure XSD, taken from the installed libcosimc binary."""
    import libcosimpy
    lib = Path(libcosimpy.__file__).parent / "libcosimc" / "libcosimc.so"
    blob = lib.read_bytes()
    for m in re.finditer(rb"<xs:schema.*?</xs:schema>", blob, re.S):
        text = m.group(0)
        if NS.encode() in text[:600]:
            return etree.XMLSchema(etree.fromstring(text))
    raise RuntimeError(f"no OspSystemStructure schema found in {lib}")


def validate_osp(path):
    schema = osp_schema()
    doc = etree.parse(str(path))
    if schema.validate(doc):
        return []
    return [f"{e.message} (line {e.line})" for e in schema.error_log]


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir")
    add_system_arguments(ap)
    ap.add_argument("--copy", action="store_true", help="copy the FMUs next to the file")
    ap.add_argument("--step", type=float, default=1e-4)
    a = ap.parse_args(argv)
    fmus, conns, overrides = system_from_arguments(ap, a)
    path = write_osp(a.out_dir, fmus, conns, a.step, overrides, a.copy)
    return report_problems(validate_osp(path), path)
