"""The layout of the Rust sources, as docs/architecture.md describes it, checked on every run.

Per crate (servo-model, the FMI crate servo_fmu, the exporter build-fmu), from the `use`
paths between its files (comments, strings and test-only files left out):

- every file sits on one floor of the crate's table below, and no file imports a file of a
  floor above its own ("no import back up");
- no two files import each other, directly or round a circle;
- the two FMI faces never import each other; the model crate and the exporter never name
  the FMI crate;
- in the FMI core, every module but the raw-pointer helpers forbids unsafe code;
- no source file is over 800 lines and no function over 120 lines (from its `fn` line to
  its closing brace; rustfmt's layout, which CI enforces, makes the braces findable).

A new file must be given a floor here: the test names any file that has none.
"""

import fnmatch
import os
import re

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# (crate directory, crate name as `use` spells it, floors from the bottom: glob patterns of
# module paths relative to the crate's src/, without `.rs`; `mod.rs` names its folder)
CRATES = [
    (
        "servo-model/src",
        "servo_model",
        [
            ("numerics and errors", ["math", "dual", "signals", "ode", "model/error"]),
            (
                "the model interface",
                ["arrays", "variables", "model", "model/*", "dyn_model", "array_rows"],
            ),
            ("plant and controller", ["plant", "plant/*", "controller", "controller/*"]),
            ("presets and the closed loop", ["presets", "closed_loop", "closed_loop/*", "summary"]),
            ("the FMU models", ["fmus", "fmus/*", "fmus/*/*"]),
            ("the crate root and programs", ["lib", "bin/*", "bin/*/*"]),
        ],
    ),
    (
        "src",
        "servo_fmu",
        [
            ("the state machine's states", ["fmi_core/state"]),
            ("the operation table", ["operations"]),
            ("the generic core", ["fmi_core", "fmi_core/*"]),
            ("the C boundary both faces share", ["component"]),
            ("the faces", ["fmi2", "fmi2/*", "fmi2/*/*", "fmi3", "fmi3/*", "fmi3/*/*"]),
            ("the crate root and test support", ["lib", "test_support", "test_support/*"]),
        ],
    ),
    (
        "build-fmu/src",
        "build_fmu",
        [
            ("leaves", ["error", "time", "units", "version", "conventions", "mathml"]),
            ("formats", ["schema", "markdown"]),
            ("FMI 2.0 description", ["describe", "describe/*", "schema3"]),
            ("FMI 3.0 description", ["describe3", "describe3/*"]),
            ("pages and archives", ["docs", "docs/*", "package", "package/*"]),
            ("the generated docs page", ["fmus_md"]),
            ("the crate root and program", ["lib", "main"]),
        ],
    ),
]

MAX_FILE_LINES = 800
MAX_FN_LINES = 120


def strip(src):
    """Source without comments and string literals (a `use` in a doc string is not one)."""
    src = re.sub(r"//[^\n]*", "", src)
    src = re.sub(r"/\*.*?\*/", "", src, flags=re.S)
    return re.sub(r'"(?:[^"\\\n]|\\.)*"', '""', src)


def cfg_test_mods(src):
    """Names of the `mod x;` declarations under `#[cfg(test)]` (test-only files)."""
    return set(re.findall(r"#\[cfg\(test\)\]\s*(?:#\[[^\]]*\]\s*)*(?:pub(?:\([^)]*\))?\s+)?mod\s+(\w+)\s*;", src))


def modules(src_dir):
    """Module path -> file, without test-only files (those declared under #[cfg(test)],
    and everything below them)."""
    out = {}
    for d, _, files in os.walk(src_dir):
        for f in files:
            if f.endswith(".rs"):
                p = os.path.join(d, f)
                rel = os.path.relpath(p, src_dir)[:-3].split(os.sep)
                if rel[-1] == "mod" or rel == ["lib"] or rel == ["main"]:
                    rel = rel[:-1] if rel[-1] == "mod" else rel
                out[tuple(rel)] = p
    test_only = set()
    for m, p in out.items():
        parent = m if p.endswith(("mod.rs", "lib.rs", "main.rs")) else m[:-1]
        if m in (("lib",), ("main",)):
            parent = ()
        for name in cfg_test_mods(open(p).read()):
            test_only.add(parent + (name,))
    return {
        m: p
        for m, p in out.items()
        if not any(m[: len(t)] == t for t in test_only) and m[-1:] != ("tests",)
    }


def imports(mods, crate):
    """Module -> the modules its non-test code names by path (crate::, super::, crate name)."""
    graph = {m: set() for m in mods}
    for m, p in mods.items():
        src = strip(open(p).read())
        # test modules written inline
        src = re.sub(r"#\[cfg\(test\)\]\s*mod \w+\s*\{.*", "", src, flags=re.S)
        here = [] if m in (("lib",), ("main",)) else list(m)  # the module's own path
        children = set(re.findall(r"\bmod\s+(\w+)\s*;", src))
        paths = re.findall(r"(?<![\w:])(crate|super|self|" + crate + r"|\w+)((?:::\w+)+)", src)
        for base, rest in paths:
            segs = [s for s in rest.split("::") if s]
            if base not in ("crate", "super", "self", crate):
                if base not in children:  # an external crate, a type's associated item
                    continue
                base, segs = "self", [base] + segs
            if base == "self":
                path = here + segs
            elif base == "super":
                path, up = list(here), 1
                while segs and segs[0] == "super":
                    segs, up = segs[1:], up + 1
                path = path[: len(path) - up] + segs if len(path) >= up else segs
            else:
                path = segs
            for n in range(len(path), 0, -1):
                t = tuple(path[:n])
                if t in mods:
                    if t != m and m[: len(t)] != t:  # a module may name its parents' items
                        graph[m].add(t)
                    break
    return graph


def floor_of(m, floors):
    name = "/".join(m) or "lib"
    for i, (_, patterns) in enumerate(floors):
        if any(fnmatch.fnmatchcase(name, pat) for pat in patterns):
            return i
    return None


def circles(graph):
    """Strongly connected components with more than one module (Tarjan)."""
    index, low, stack, on, found = {}, {}, [], set(), []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                found.append(sorted("/".join(x) for x in comp))

    for v in graph:
        if v not in index:
            visit(v)
    return found


@pytest.mark.parametrize("src_dir,crate,floors", CRATES, ids=[c[1] for c in CRATES])
def test_floors_and_circles(src_dir, crate, floors):
    mods = modules(os.path.join(ROOT, src_dir))
    graph = imports(mods, crate)
    unplaced = sorted("/".join(m) for m in mods if floor_of(m, floors) is None)
    assert not unplaced, f"{crate}: files on no floor (add them to CRATES): {unplaced}"
    up = []
    for m, targets in graph.items():
        for t in targets:
            if floor_of(t, floors) > floor_of(m, floors):
                up.append(
                    f"{'/'.join(m)} ({floors[floor_of(m, floors)][0]}) imports "
                    f"{'/'.join(t)} ({floors[floor_of(t, floors)][0]})"
                )
    assert not up, f"{crate}: imports back up a floor:\n" + "\n".join(sorted(up))
    assert not circles(graph), f"{crate}: files that import each other: {circles(graph)}"


def test_the_faces_and_the_model_crate_stay_apart():
    mods = modules(os.path.join(ROOT, "src"))
    graph = imports(mods, "servo_fmu")
    for a, b in [("fmi2", "fmi3"), ("fmi3", "fmi2")]:
        bad = sorted("/".join(m) for m, ts in graph.items() if m[0] == a and any(t[0] == b for t in ts))
        assert not bad, f"the {a} face imports the {b} face: {bad}"
    for src_dir in ["servo-model/src", "build-fmu/src"]:
        for m, p in modules(os.path.join(ROOT, src_dir)).items():
            # (the exporter builds the FMI crate with cargo: it may name the package, never
            # its items)
            assert not re.search(r"\bservo_fmu::", strip(open(p).read())), f"{p} uses the FMI crate"
    for manifest in ["servo-model/Cargo.toml", "build-fmu/Cargo.toml"]:
        deps = open(os.path.join(ROOT, manifest)).read()
        assert not re.search(r"^servo[-_]fmu\s*=", deps, flags=re.M), f"{manifest} depends on the FMI crate"


def test_unsafe_code_is_forbidden_in_the_core_but_the_pointer_helpers():
    core = os.path.join(ROOT, "src", "fmi_core")
    missing = [
        f
        for f in sorted(os.listdir(core))
        if f.endswith(".rs") and f not in ("mod.rs", "args.rs")
        and "#![forbid(unsafe_code)]" not in open(os.path.join(core, f)).read()
    ]
    assert not missing, f"core modules without #![forbid(unsafe_code)]: {missing}"
    model_lib = open(os.path.join(ROOT, "servo-model", "src", "lib.rs")).read()
    assert "#![forbid(unsafe_code)]" in model_lib


def rust_files():
    for top in ["src", "servo-model", "build-fmu", "tests", "benches", "examples", "fuzz", "tools"]:
        for d, dirs, files in os.walk(os.path.join(ROOT, top)):
            dirs[:] = [x for x in dirs if x not in ("target", ".venv", "corpus", "artifacts")]
            for f in files:
                if f.endswith(".rs"):
                    yield os.path.join(d, f)


FN = re.compile(r"^(\s*)(?:pub(?:\([^)]*\))?\s+)?(?:const\s+)?(?:async\s+)?(?:unsafe\s+)?(?:extern\s+\"C\"\s+)?fn\s+(\w+)")


def long_functions(path):
    lines = open(path).read().split("\n")
    out = []
    for i, line in enumerate(lines):
        m = FN.match(line)
        if not m or line.rstrip().endswith(("}", ";")):
            continue
        indent = m.group(1)
        for j in range(i + 1, len(lines)):
            if lines[j].startswith(indent + "}") and not lines[j][len(indent)].isspace():
                if j - i + 1 > MAX_FN_LINES:
                    out.append(f"{os.path.relpath(path, ROOT)}:{i + 1} {m.group(2)} ({j - i + 1} lines)")
                break
    return out


def test_file_and_function_sizes():
    big_files = []
    big_fns = []
    for p in rust_files():
        n = open(p).read().count("\n")
        if n > MAX_FILE_LINES:
            big_files.append(f"{os.path.relpath(p, ROOT)} ({n} lines)")
        big_fns += long_functions(p)
    assert not big_files, f"files over {MAX_FILE_LINES} lines: {big_files}"
    assert not big_fns, f"functions over {MAX_FN_LINES} lines:\n" + "\n".join(big_fns)


def test_the_checks_see_what_they_look_for(tmp_path):
    """The detectors find a long function, a circle and an import back up (so the tests
    above cannot pass by seeing nothing)."""
    f = tmp_path / "x.rs"
    f.write_text("fn long() {\n" + "    let a = 1;\n" * 130 + "}\nfn short() {}\n")
    assert [s.split()[1] for s in long_functions(str(f))] == ["long"]
    src = tmp_path / "src"
    src.mkdir()
    (src / "lib.rs").write_text("pub mod a;\npub mod b;\n#[cfg(test)]\nmod t;\n")
    (src / "a.rs").write_text("use crate::b::B; // crate::t\npub struct A;\n")
    (src / "b.rs").write_text("use crate::a::A;\npub struct B;\n")
    (src / "t.rs").write_text("use crate::a::A;\n")
    mods = modules(str(src))
    assert set(mods) == {("lib",), ("a",), ("b",)}
    graph = imports(mods, "x")
    assert graph[("a",)] == {("b",)} and graph[("b",)] == {("a",)}
    assert circles(graph) == [["a", "b"]]
    floors = [("low", ["a"]), ("high", ["b", "lib"])]
    assert floor_of(("a",), floors) < floor_of(("b",), floors)
