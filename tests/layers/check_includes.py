#!/usr/bin/python3
"""Fails when a module includes a header of a module it did not declare, or a
header another module keeps private.

The manifest (written by CMake, see raildyn_module in the top-level CMakeLists)
has one line per module: "target folder : declared dependencies | public headers".
A source file belongs to the module whose folder is the longest prefix of its
path; each of its `#include "a/b.hpp"` must resolve to its own module or to one it
reaches through declared dependencies. CMake links exactly the declared
dependencies, so an include outside them is an arrow the layering does not allow
(e.g. the input layer including a scenario kind). Another module's header must be
one of its PUBLIC_HEADERS: the rest are its own (tests and benchmarks may include
any header, to test the internals). Also fails on a cycle between modules and on a
listed public header that does not exist.

usage: check_includes.py MANIFEST SOURCE_DIR
"""
import pathlib
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def read_manifest(path):
    modules = {}
    for line in pathlib.Path(path).read_text().splitlines():
        if not line.strip():
            continue
        head, _, rest = line.partition(":")
        deps, _, headers = rest.partition("|")
        name, folder = head.split()
        modules[name] = (folder, deps.split(), {folder + "/" + h for h in headers.split()})
    return modules


def closure(modules):
    reach = {}

    def visit(name, stack):
        if name in reach:
            return reach[name]
        if name in stack:
            raise SystemExit("module cycle: " + " -> ".join(stack + [name]))
        seen = set()
        for dep in modules.get(name, ("", [], set()))[1]:
            seen.add(dep)
            seen |= visit(dep, stack + [name])
        reach[name] = seen
        return seen

    for name in modules:
        visit(name, [])
    return reach


def owner(path, folders):
    best = None
    for name, folder in folders.items():
        if path == folder or path.startswith(folder + "/"):
            if best is None or len(folder) > len(folders[best]):
                best = name
    return best


def main():
    manifest, source_dir = sys.argv[1], pathlib.Path(sys.argv[2])
    modules = read_manifest(manifest)
    reach = closure(modules)
    folders = {name: folder for name, (folder, _, _) in modules.items()}
    problems = []
    for name, (_, _, headers) in modules.items():
        for h in sorted(headers):
            if not (source_dir / h).exists():
                problems.append(f"{name}: PUBLIC_HEADERS lists {h}, which does not exist")
    checked = 0
    for file in sorted(source_dir.rglob("*")):
        if file.suffix not in (".cpp", ".hpp"):
            continue
        rel = file.relative_to(source_dir).as_posix()
        module = owner(rel, folders)
        if module is None:
            continue  # tests, bench: they may include anything they link
        for include in INCLUDE.findall(file.read_text(errors="replace")):
            target = owner(include, folders)
            if target is None:
                if (file.parent / include).exists() or (source_dir / include).exists():
                    problems.append(f"{rel}: includes {include}, which belongs to no module")
                continue
            checked += 1
            if target == module:
                continue
            if target not in reach[module]:
                problems.append(f"{rel} ({module}): includes {include} of {target}, "
                                f"which {module} does not declare (DEPENDS in its CMakeLists.txt)")
            elif include not in modules[target][2]:
                problems.append(f"{rel} ({module}): includes {include}, a header private to {target} "
                                f"(list it in PUBLIC_HEADERS of {folders[target]}/CMakeLists.txt if {target} "
                                f"offers it)")
    for p in problems:
        print(p)
    print(f"{checked} includes in {len(modules)} modules checked, {len(problems)} not allowed")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
