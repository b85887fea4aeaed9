#!/usr/bin/env python3
"""The FuseSoC core file against the tree:

    check_core.py CORE FILE_LIST ROOT [BASE]

CORE parses as YAML with the CAPI=2 header; every file it names exists
(relative to BASE, by default CORE's folder, as FuseSoC reads it); its verilogSource files are exactly
those of FILE_LIST (paths from ROOT), and its include file the one
FILE_LIST's +incdir+ points to; each parameter is a parameter of the top
module; the lint target runs Verilator in lint-only mode. Exit 0, or 1 with
one line "CORE: what is wrong".
"""
import os
import re
import sys

import yaml


def fail(core, what):
    print(f"{core}: {what}", file=sys.stderr)
    sys.exit(1)


def listed_sources(file_list, root):
    sources, incdirs = [], []
    with open(file_list, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line.startswith("//"):
                continue
            if line.startswith("+incdir+"):
                incdirs.append(os.path.realpath(os.path.join(root, line[len("+incdir+"):])))
            else:
                sources.append(os.path.realpath(os.path.join(root, line)))
    return sources, incdirs


def main():
    if len(sys.argv) not in (4, 5):
        print("usage: check_core.py CORE FILE_LIST ROOT [BASE]", file=sys.stderr)
        sys.exit(2)
    core, file_list, root = sys.argv[1:4]
    with open(core, encoding="utf-8") as f:
        text = f.read()
    if not text.startswith("CAPI=2:\n"):
        fail(core, "expected the first line 'CAPI=2:'")
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        fail(core, "not YAML: " + " ".join(str(e).split()))
    if not re.fullmatch(r"[\w-]+:[\w-]+:[\w-]+:\d+\.\d+\.\d+", str(doc.get("name", ""))):
        fail(core, "name: expected VENDOR:LIBRARY:NAME:VERSION")
    core_dir = sys.argv[4] if len(sys.argv) == 5 else os.path.dirname(os.path.abspath(core))

    sources, includes = [], []
    for set_name, fileset in (doc.get("filesets") or {}).items():
        for entry in fileset.get("files") or []:
            name, attrs = (next(iter(entry.items())) if isinstance(entry, dict) else (entry, {}))
            path = os.path.realpath(os.path.join(core_dir, name))
            if not os.path.isfile(path):
                fail(core, f"filesets.{set_name}: {name}: no such file")
            if fileset.get("file_type") == "verilogSource":
                (includes if (attrs or {}).get("is_include_file") else sources).append(path)

    want, incdirs = listed_sources(file_list, root)
    if sorted(sources) != sorted(want):
        extra = sorted(set(sources) - set(want))
        missing = sorted(set(want) - set(sources))
        fail(core, f"verilogSource files differ from {file_list}: "
                   f"not listed there {extra}, missing here {missing}")
    if not includes or any(os.path.dirname(p) not in incdirs for p in includes):
        fail(core, f"expected the include file of {file_list}'s +incdir+")

    targets = doc.get("targets") or {}
    top = targets.get("default", {}).get("toplevel")
    top_file = next((p for p in sources if os.path.basename(p) == f"{top}.v"), None)
    if not top_file:
        fail(core, f"targets.default.toplevel: expected a module of the RTL, got {top!r}")
    with open(top_file, encoding="utf-8") as f:
        declared = set(re.findall(r"\bparameter\s+(?:integer\s+)?(\w+)", f.read()))
    for name in doc.get("parameters") or {}:
        if name not in declared:
            fail(core, f"parameters.{name}: not a parameter of {top}")
    lint = targets.get("lint", {})
    if lint.get("default_tool") != "verilator" or \
            (lint.get("tools") or {}).get("verilator", {}).get("mode") != "lint-only":
        fail(core, "targets.lint: expected Verilator in lint-only mode")
    print(f"{core}: {len(sources)} sources as {file_list}, "
          f"{len(doc.get('parameters') or {})} parameters, targets {', '.join(targets)}")


if __name__ == "__main__":
    main()
