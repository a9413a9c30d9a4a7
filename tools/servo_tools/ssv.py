"""SSP 1.0 parameter-value files (SystemStructureParameterValues, `.ssv`): writing one from
(name, type, value) triples with the units of a model description, and reading one back
into typed values. `ssp` (the .ssp archives) and `presets` (the presets as parameter sets)
both use it.

A written file holds one ssv:ParameterSet: ssv:Parameters, one ssv:Parameter per value
with its typed element (ssv:Real with its unit, ssv:Integer, ssv:Boolean), and ssv:Units
with the definitions (ssc:Unit/ssc:BaseUnit, SI exponents, factor, offset) of the units
used, so that the file is complete on its own.
"""
from __future__ import annotations

import os

from lxml import etree

NS = {
    "ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
    "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
    "ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues",
}
BASE_UNITS = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")
_CONVERT = {"Real": float, "Integer": int, "Boolean": lambda s: s.strip().lower() in ("true", "1"),
            "String": str}


def q(prefix, tag):
    """The qualified name {namespace}tag of an SSP element."""
    return f"{{{NS[prefix]}}}{tag}"


def fmt_value(value, typ):
    """The SSV text of a value: true/false, an integer, or the shortest float repr."""
    if typ == "Boolean":
        if isinstance(value, str):
            value = value.strip().lower() in ("true", "1")
        return "true" if value in (True, 1) else "false"
    if typ == "Integer":
        return str(int(value))
    return repr(float(value))


def unit_element(parent, name, unit_def):
    """An ssc:Unit with its ssc:BaseUnit (from an fmpy Unit definition) under parent."""
    ue = etree.SubElement(parent, q("ssc", "Unit"), name=name)
    bu = unit_def.baseUnit
    attrs = {}
    if bu is not None:
        for b in BASE_UNITS:
            e = getattr(bu, b, 0)
            if e:
                attrs[b] = str(int(e))
        if getattr(bu, "factor", 1.0) != 1.0:
            attrs["factor"] = repr(float(bu.factor))
        if getattr(bu, "offset", 0.0) != 0.0:
            attrs["offset"] = repr(float(bu.offset))
    etree.SubElement(ue, q("ssc", "BaseUnit"), **attrs)
    return ue


def build_ssv(values, md, set_name, description=None):
    """The ParameterSet tree of `values` [(name, type, value)] for the model description
    `md` (fmpy's; it gives each Real its unit and the unit definitions)."""
    units = {v.name: v.unit for v in md.modelVariables}
    unit_defs = {u.name: u for u in md.unitDefinitions}
    attrs = {"version": "1.0", "name": set_name}
    if description:
        attrs["description"] = description
    root = etree.Element(q("ssv", "ParameterSet"), nsmap={"ssv": NS["ssv"], "ssc": NS["ssc"]},
                         **attrs)
    ps = etree.SubElement(root, q("ssv", "Parameters"))
    used = []
    for name, typ, value in values:
        p = etree.SubElement(ps, q("ssv", "Parameter"), name=name)
        a = {"value": fmt_value(value, typ)}
        if typ == "Real" and units.get(name):
            a["unit"] = units[name]
            if units[name] not in used:
                used.append(units[name])
        etree.SubElement(p, q("ssv", typ), **a)
    if used:
        ue = etree.SubElement(root, q("ssv", "Units"))
        for u in sorted(used):
            if u not in unit_defs:
                raise ValueError(f"unit {u!r} has no definition in {md.modelName}'s model description")
            unit_element(ue, u, unit_defs[u])
    return root


def xml_bytes(tree):
    return etree.tostring(tree, xml_declaration=True, encoding="UTF-8", pretty_print=True)


def read_ssv_tree(root):
    """{name: value} of a parsed ParameterSet, typed as its elements say."""
    out = {}
    for p in root.iterfind(".//ssv:Parameter", NS):
        typed = p[0]
        typ = etree.QName(typed).localname
        if typ not in _CONVERT:
            raise ValueError(f"parameter {p.get('name')}: unsupported SSV type {typ}")
        out[p.get("name")] = _CONVERT[typ](typed.get("value"))
    return out


def read_ssv(path):
    """{name: value} of an .ssv file (bool, int, float or str as its elements say)."""
    return read_ssv_tree(etree.parse(os.fspath(path)).getroot())


def read_ssv_types(path):
    """{name: SSV type} of an .ssv file (Real, Integer, Boolean, String)."""
    root = etree.parse(os.fspath(path)).getroot()
    return {p.get("name"): etree.QName(p[0]).localname
            for p in root.iterfind(".//ssv:Parameter", NS)}


def set_name(path):
    """The ParameterSet's name of an .ssv file."""
    return etree.parse(os.fspath(path)).getroot().get("name")
