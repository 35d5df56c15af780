#!/usr/bin/python3
"""The include check can fail: on a small module tree it passes what the layering
allows and reports an undeclared module, a private header, a stale public header
and a cycle (check_includes.py)."""
import pathlib
import subprocess
import sys
import tempfile

CHECK = pathlib.Path(__file__).with_name("check_includes.py")


def run(tree, manifest):
    with tempfile.TemporaryDirectory() as d:
        root = pathlib.Path(d)
        for path, text in tree.items():
            (root / path).parent.mkdir(parents=True, exist_ok=True)
            (root / path).write_text(text)
        (root / "modules.txt").write_text(manifest)
        p = subprocess.run([sys.executable, str(CHECK), str(root / "modules.txt"), str(root)],
                           capture_output=True, text=True)
        return p.returncode, p.stdout + p.stderr


BASE = {"a/pub.hpp": "", "a/own.hpp": "", "a/a.cpp": '#include "a/own.hpp"\n'}
MANIFEST = "lib_a a :  | pub.hpp\nlib_b b : lib_a | b.hpp\nlib_c c :  | \n"


def expect(tree, manifest, code, needle=None):
    rc, out = run({**BASE, **tree}, manifest)
    assert rc == code, f"exit {rc}, expected {code}:\n{out}"
    assert needle is None or needle in out, f"'{needle}' not in:\n{out}"


expect({"b/b.hpp": "", "b/b.cpp": '#include "a/pub.hpp"\n#include "b/b.hpp"\n'}, MANIFEST, 0)
expect({"b/b.hpp": "", "b/b.cpp": '#include "a/own.hpp"\n'}, MANIFEST, 1, "a header private to lib_a")
expect({"b/b.hpp": "", "c/c.cpp": '#include "a/pub.hpp"\n'}, MANIFEST, 1, "which lib_c does not declare")
expect({"b/b.hpp": ""}, MANIFEST + "lib_d d :  | gone.hpp\n", 1, "PUBLIC_HEADERS lists d/gone.hpp")
expect({"b/b.hpp": ""}, "lib_a a : lib_b | pub.hpp\nlib_b b : lib_a | b.hpp\n", 1, "module cycle")
print("check_includes: 5 cases as expected")
