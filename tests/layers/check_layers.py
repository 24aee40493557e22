#!/usr/bin/env python3
"""The engine's layer rule and the include style, checked against the compiler.

  check_layers.py rule <build dir>    every layer against every other: an
      include of a layer it may use preprocesses with that layer's real compile
      command (from compile_commands.json); one of a layer it may not use fails
      with "No such file". The rule is written here, apart from the CMake that
      builds the layers, so a link added there to let a layer reach upward fails
      this test.
  check_layers.py style <source dir>  every quoted #include in the sources
      names a file by its path from the repository root (one style: the path
      is the same wherever the header is included from).

cad/ (STEP and IGES through OpenCASCADE, issue 38) is no layer of the engine:
the app links it, and donut::engine and donut::gl never do. `rule` checks that
no layer's compile command finds a cad/ header when OpenCASCADE is built
(cad/ has compile commands then), and `style` that no source of engine/,
input/ or passes/ (donut::gl) names one.
"""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

# What each layer may include besides itself (docs/architecture.md's table).
MAY_USE = {
    "base": [],
    "surface": ["base"],
    "adaptive": ["base", "surface"],
    "mesh": ["base", "surface", "adaptive"],
    "scene": ["base", "surface"],
    "io": ["base", "surface", "adaptive", "mesh", "scene"],
    "input": ["base"],
}
FOLDER = {layer: f"engine/{layer}" for layer in MAY_USE}
FOLDER["input"] = "input"


def first_header(source_dir, folder):
    headers = sorted(f for f in os.listdir(os.path.join(source_dir, folder)) if f.endswith(".h"))
    return f"{folder}/{headers[0]}"


def compiled_sources(file):
    """The sources a compile command compiles: its file, or in a unity build
    (CMAKE_UNITY_BUILD, scripts/test) the sources its Unity/unity_N file includes."""
    if os.sep + "Unity" + os.sep not in file:
        return [file]
    with open(file) as f:
        return [line.split('"')[1] for line in f if line.startswith("#include \"")]


def layer_commands(build_dir, source_dir):
    """One real compile command per layer: that of a source in its folder."""
    with open(os.path.join(build_dir, "compile_commands.json")) as f:
        entries = json.load(f)
    commands = {}
    for layer, folder in FOLDER.items():
        prefix = os.path.join(source_dir, folder) + os.sep
        for e in entries:
            if any(os.path.dirname(s) == prefix.rstrip(os.sep) for s in compiled_sources(e["file"])):
                commands[layer] = (e["directory"], shlex.split(e["command"]), e["file"])
                break
        if layer not in commands:
            sys.exit(f"no compile command for a source in {folder}/: is {layer} still a layer?")
    return commands


def preprocess(command, probe):
    directory, args, source = command
    # The layer's own command, with the probe in place of its source and only
    # the preprocessor run: the include roots are exactly those of the layer.
    out = []
    skip = False
    for a in args:
        if skip:
            skip = False
            continue
        if a in ("-o", "-c"):
            skip = True
            continue
        if a == source:
            continue
        out.append(a)
    out += ["-E", "-o", os.devnull, probe]
    result = subprocess.run(out, cwd=directory, capture_output=True, text=True)
    return result.returncode, result.stderr


def check_rule(build_dir):
    source_dir = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    commands = layer_commands(build_dir, source_dir)
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        for layer, command in commands.items():
            # The probe sits in a folder of its own: a quoted include searches
            # the including file's folder first, and this one has no headers.
            for other in MAY_USE:
                header = first_header(source_dir, FOLDER[other])
                probe = os.path.join(tmp, f"{layer}_includes_{other}.cpp")
                with open(probe, "w") as f:
                    f.write(f'#include "{header}"\n')
                rc, err = preprocess(command, probe)
                allowed = other == layer or other in MAY_USE[layer]
                if allowed and rc != 0:
                    failures.append(f"{layer} may include {header}, but it does not build:\n{err}")
                elif not allowed and rc == 0:
                    failures.append(f"{layer} may not include {header} ({other} is not below it), but it builds")
                elif not allowed and "No such file" not in err:
                    failures.append(f"{layer} including {header} fails, but not for want of the header:\n{err}")
                print(f"{layer:9} includes {other:9} {'builds' if rc == 0 else 'does not build'}"
                      f" ({'allowed' if allowed else 'forbidden'})")
            failures += check_no_cad(layer, command, source_dir, tmp)
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


# The optional CAD exchange: above every layer, included by none.
CAD_FOLDER = "cad"
NO_CAD_FOLDERS = ["engine", "input", "passes"]


def check_no_cad(layer, command, source_dir, tmp):
    cad_dir = os.path.join(source_dir, CAD_FOLDER)
    if not os.path.isdir(cad_dir):
        return []
    header = first_header(source_dir, CAD_FOLDER)
    probe = os.path.join(tmp, f"{layer}_includes_cad.cpp")
    with open(probe, "w") as f:
        f.write(f'#include "{header}"\n')
    rc, err = preprocess(command, probe)
    print(f"{layer:9} includes {'cad':9} {'builds' if rc == 0 else 'does not build'} (forbidden)")
    if rc == 0:
        return [f"{layer} may not include {header} (cad/ is above the engine), but it builds"]
    if "No such file" not in err:
        return [f"{layer} including {header} fails, but not for want of the header:\n{err}"]
    return []


# Headers made by the build, included by name from its include roots.
GENERATED = {"donut_version.h", "editor/input/default_bindings_json.h"}
SOURCE_DIRS = ["app", "benchmarks", "cad", "editor", "engine", "examples", "fuzz", "input", "passes", "reference",
               "render", "testing", "tests", "tools"]


def check_style(source_dir):
    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
    bad = []
    for top in SOURCE_DIRS:
        for folder, dirs, files in os.walk(os.path.join(source_dir, top)):
            dirs[:] = [d for d in dirs if d != "node_modules"]
            for name in files:
                if not name.endswith((".h", ".cpp", ".cc", ".in")):
                    continue
                path = os.path.join(folder, name)
                with open(path, errors="replace") as f:
                    text = f.read()
                for m in include.finditer(text):
                    header = m.group(1)
                    if header.startswith(CAD_FOLDER + "/") and top in NO_CAD_FOLDERS:
                        line = text.count("\n", 0, m.start()) + 1
                        bad.append(f'{os.path.relpath(path, source_dir)}:{line}: #include "{header}": {top}/ may '
                                   f"not use cad/ (donut::engine and donut::gl never depend on OpenCASCADE)")
                    if header in GENERATED or os.path.isfile(os.path.join(source_dir, header)):
                        continue
                    line = text.count("\n", 0, m.start()) + 1
                    bad.append(f'{os.path.relpath(path, source_dir)}:{line}: #include "{header}" is not a path '
                               f"from the repository root")
    for b in bad:
        print(b)
    print(f"{len(bad)} include(s) not in the one style")
    return 1 if bad else 0


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] not in ("rule", "style"):
        sys.exit(__doc__)
    sys.exit(check_rule(sys.argv[2]) if sys.argv[1] == "rule" else check_style(sys.argv[2]))
