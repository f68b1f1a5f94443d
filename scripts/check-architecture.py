#!/usr/bin/env python3
"""Checks two rules of the code's architecture (docs/architecture.md).

1. Layers include one way only. Every `#include "gaitcont/..."` in lib/, apps/ and
   python/src/ is checked against the layer of the including file: a file may include
   headers of its own directory and of lower layers; directories of the same rank (optimize
   and scan) may not include each other.
2. Files stay small: a source file (lib/, apps/, python/src/, tests/, bench/) over 500 lines
   says why in a comment containing "longer than 500 lines".

Exit status 1 and one line per offence when a rule is broken.

    python3 scripts/check-architecture.py [REPO_ROOT]
"""
import pathlib
import re
import sys

# Lowest first. One rank may hold several directories; they are peers and may not include
# each other, except at rank 0 (small shared utilities).
LAYERS = [
    ("internal", "common", "version.h"),  # Eigen wrapper, worker pool; interrupts, safe files
    ("model",),              # the walkers' equations, parameters, step records
    ("sim",),                # integration of one step of a hybrid model
    ("poincare",),           # return maps, fixed points, Floquet multipliers, walks
    ("continuation",),       # branches, bifurcations, the gait finder
    ("optimize", "scan", "analysis"),  # optimisation, design maps, gait analysis
    ("models.h",),           # the model registry, plugins (models.h, register_model.h, plugin.h)
    ("io",),                 # parameter files, reports, JSON, figures
    ("studies",),            # the paper's studies built on all of the above
    ("apps", "python"),      # the command line and the Python module
]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}
INCLUDE = re.compile(r'^\s*#\s*include\s+"gaitcont/([^"]+)"', re.M)


# The files at the top level of gaitcont/ that make up the registry's layer.
REGISTRY_FILES = ("models.h", "models.cc", "register_model.h", "plugin.h", "plugin.cc")


def layer_of_header(path):
    """The layer of an included header, from its path under gaitcont/."""
    head = path.split("/", 1)[0]
    if "/" in path:
        return head
    return "models.h" if path in REGISTRY_FILES else path  # e.g. "version.h"


def layer_of_file(root, f):
    rel = f.relative_to(root).parts
    if rel[0] in ("apps", "python"):
        return rel[0]
    if rel[0] == "lib":
        # lib/include/gaitcont/<layer>/... or lib/src/<layer>/... or lib/src/models.cc
        parts = rel[3:] if rel[1] == "include" else rel[2:]
        if len(parts) == 1:
            return "models.h" if parts[0] in REGISTRY_FILES else None
        return parts[0]
    return None


MAX_LINES = 500
LONG_FILE_REASON = re.compile(r"//.*longer than 500 lines", re.I)


def long_files(root):
    """Source files over MAX_LINES lines without a comment saying why."""
    bad = []
    for top in ("lib", "apps", "python/src", "tests", "bench"):
        for f in sorted((root / top).rglob("*")):
            if f.suffix not in (".h", ".cc") or not f.is_file():
                continue
            text = f.read_text(errors="replace")
            n = text.count("\n")
            if n > MAX_LINES and not LONG_FILE_REASON.search(text):
                bad.append(f"{f.relative_to(root)}: {n} lines, and no comment says why it is "
                           f"longer than {MAX_LINES} lines")
    return bad


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    bad = []
    checked = 0
    for top in ("lib", "apps", "python/src"):
        for f in sorted((root / top).rglob("*")):
            if f.suffix not in (".h", ".cc") or not f.is_file():
                continue
            layer = layer_of_file(root, f)
            if layer is None:
                continue
            if layer not in RANK:
                bad.append(f"{f.relative_to(root)}: directory '{layer}' has no layer in "
                           "scripts/check-architecture.py")
                continue
            for m in INCLUDE.finditer(f.read_text(errors="replace")):
                checked += 1
                target = layer_of_header(m.group(1))
                if target not in RANK:
                    bad.append(f"{f.relative_to(root)}: includes gaitcont/{m.group(1)}, "
                               "which has no layer")
                    continue
                if target == layer:
                    continue
                if RANK[target] > RANK[layer] or (RANK[target] == RANK[layer] and RANK[layer] > 0):
                    bad.append(f"{f.relative_to(root)}: layer '{layer}' includes "
                               f"gaitcont/{m.group(1)} of layer '{target}' "
                               f"({'higher' if RANK[target] > RANK[layer] else 'a peer'})")
    bad += long_files(root)
    for line in bad:
        print(line)
    if checked == 0:
        print("no includes found: wrong repository root?")
        return 1
    print(f"check-architecture: {checked} includes checked against the layer order; "
          f"{len(bad)} offences")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
