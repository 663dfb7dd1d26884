#!/usr/bin/env python3
"""Checks that the rooms of lblcheck include only what docs/ARCHITECTURE.md allows.

Three rules, read off every #include "room/..." of the sources:
1. A library folder includes only the rooms below it (ALLOWED), so the
   dependency direction stays one way: scenarios, acoustics and oracle know
   nothing of estimators, transports, reports or the CLI.
2. A room's internal/ headers are its own: only that room, its tests
   (tests/ROOM/) and the benchmarks include them.
3. A room's public headers (the top of its folder) do not include its
   internal/ ones, which would hand them to every room that includes them.

Usage: check_layering.py SOURCE_DIR. Exit 0 when both hold, 1 with every
offending line listed. check_layering.py --self-test shows that it catches
each kind of offence in a small tree it writes itself.
"""
import os
import re
import sys

# What each library folder may include besides itself (the CMake link graph).
ALLOWED = {
    "core": set(),
    "scenarios": {"core"},
    "acoustics": {"core"},
    "oracle": {"core"},
    "reports": {"core"},
    "replies": {"core", "scenarios", "acoustics", "reports"},
    "estimators": {"core", "lblcheck"},
    "transport": {"core", "estimators", "lblcheck", "reports"},
    "conformance": {"core", "scenarios", "oracle", "transport", "reports", "lblcheck"},
    "sweep": {"core", "scenarios", "oracle", "replies", "reports", "transport"},
    "fuzz": {"core", "scenarios", "oracle", "replies", "reports", "transport", "conformance"},
    "sim": {"core", "scenarios", "replies", "reports", "transport"},
    "logs": {"core", "scenarios", "oracle", "reports", "sweep", "transport"},
    "demo": {"core", "scenarios", "replies", "reports", "sim", "sweep", "transport"},
    "diff": {"core", "reports", "sweep"},
}
# Folders whose includes are not limited by rule 1 (they sit on top; the
# libFuzzer targets, one executable per parser, are tests of every room).
UNLIMITED = {"cli", "tests", "bench", "fuzz/targets"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/([^"]+)"')
SOURCE = (".h", ".hpp", ".cpp", ".cc", ".c")


def room_of(rel_path):
    parts = rel_path.split(os.sep)
    if parts[0] == "include":
        return "lblcheck"
    if parts[:2] == ["fuzz", "targets"]:
        return "fuzz/targets"
    return parts[0]


def check(root):
    problems, checked = [], 0
    for base, dirs, files in os.walk(root):
        dirs[:] = [d for d in dirs if not d.startswith(("build", ".", "out"))]
        for name in files:
            if not name.endswith(SOURCE):
                continue
            path = os.path.join(base, name)
            rel = os.path.relpath(path, root)
            room = room_of(rel)
            if room not in ALLOWED and room not in UNLIMITED:
                continue
            with open(path, encoding="utf-8", errors="replace") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    checked += 1
                    target, rest = m.group(1), m.group(2)
                    where = f"{rel}:{number}: includes {target}/{rest}"
                    if room in ALLOWED and target != room and target not in ALLOWED[room] \
                            and target in ALLOWED:
                        problems.append(f"{where}, but {room} may include only "
                                        f"{', '.join(sorted(ALLOWED[room])) or 'nothing else'}")
                    if rest.startswith("internal/") and target != room:
                        own_tests = rel.startswith(os.path.join("tests", target) + os.sep)
                        if not own_tests and room != "bench":
                            problems.append(f"{where}: {target}/internal/ is {target}'s own "
                                            f"(include a header from the top of {target}/)")
                    public_header = name.endswith((".h", ".hpp")) and \
                        os.path.dirname(rel) == room and room in ALLOWED
                    if rest.startswith("internal/") and target == room and public_header:
                        problems.append(f"{where}: a public header of {room} includes its "
                                        f"internal/ (move the header to {room}/internal/ too, "
                                        f"or the include to a .cpp)")
    return problems, checked


def self_test():
    import tempfile
    with tempfile.TemporaryDirectory() as root:
        files = {
            "oracle/good.cpp": '#include "core/geometry.h"\n#include "oracle/internal/x.h"\n',
            "oracle/upward.cpp": '#include "transport/estimator_client.h"\n',
            "sweep/peeks.cpp": '#include "oracle/internal/multilateration_detail.h"\n',
            "tests/oracle/own.cpp": '#include "oracle/internal/x.h"\n',
            "cli/anything.cpp": '#include "sweep/sweep_runner.h"\n',
            "oracle/leaks.h": '#include "oracle/internal/x.h"\n',
            "oracle/internal/fine.h": '#include "oracle/internal/x.h"\n',
        }
        for rel, text in files.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w") as f:
                f.write(text)
        problems, checked = check(root)
    found = sorted(p.split(":")[0] for p in problems)
    expected = ["oracle/leaks.h", "oracle/upward.cpp", "sweep/peeks.cpp"]
    print(f"check_layering self-test: {checked} includes, flagged {found}")
    return 0 if found == expected else 1


def main():
    if len(sys.argv) == 2 and sys.argv[1] == "--self-test":
        return self_test()
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    problems, checked = check(sys.argv[1])
    for p in problems:
        print(p)
    print(f"check_layering: {checked} includes checked, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
