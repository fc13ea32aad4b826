#!/usr/bin/env bash
# Fails unless every case folder (tests/2d_examples/*, tests/3d_examples/*, bench, examples/*) builds
# from its own files and the library alone: no #include names a file of another case folder or of
# tests/, no include path of its CMakeLists.txt reaches outside the folder, and no source is
# compiled from elsewhere. Headers are included by bare name, so an include is resolved to the
# folder holding a file of that name; names the library also has are the library's.
# Usage: check_case_folders.sh [ROOT]   (default: the repository beside this script's folder)
set -euo pipefail
root="${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)}"
[[ -d "$root/src/shared" ]] || { echo "check_case_folders: no library under $root/src" >&2; exit 2; }

exec python3 - "$root" <<'PYTHON'
import glob
import os
import re
import sys

root = os.path.abspath(sys.argv[1])
include = re.compile(r'^\s*#\s*include\s+[<"]([^">]+)[">]', re.MULTILINE)
cmake_path = re.compile(r'\$\{(?:CMAKE_SOURCE_DIR|PROJECT_SOURCE_DIR|CMAKE_CURRENT_SOURCE_DIR)\}(/[^\s)"]*)?')

def sources(folder):
    for base, _, files in os.walk(folder):
        for name in sorted(files):
            if name.endswith((".h", ".hpp", ".cpp")):
                yield os.path.join(base, name)

library = set()
for tree in ("src", "modules"):
    for path in sources(os.path.join(root, tree)):
        library.add(os.path.basename(path))

cases = sorted(glob.glob(os.path.join(root, "tests", "2d_examples", "*", "")) +
               glob.glob(os.path.join(root, "tests", "3d_examples", "*", "")) +
               glob.glob(os.path.join(root, "examples", "*", "")) + [os.path.join(root, "bench", "")])
cases = [os.path.normpath(c) for c in cases]
owner = {}  # file name -> case folders holding it
for case in cases:
    for path in sources(case):
        owner.setdefault(os.path.basename(path), set()).add(case)
for path in sources(os.path.join(root, "tests")):  # test-only files: unit tests, fuzz targets
    if not any(path.startswith(case + os.sep) for case in cases):
        owner.setdefault(os.path.basename(path), set()).add(os.path.dirname(path))

problems = []
for case in cases:
    name = os.path.relpath(case, root)
    for path in sources(case):
        with open(path, encoding="utf-8", errors="replace") as source:
            for included in include.findall(source.read()):
                base = os.path.basename(included)
                if ".." in included.split("/"):
                    problems.append(f"{os.path.relpath(path, root)} includes {included}, outside its folder")
                elif base not in library and owner.get(base) and case not in owner[base]:
                    others = ", ".join(sorted(os.path.relpath(o, root) for o in owner[base]))
                    problems.append(f"{os.path.relpath(path, root)} includes {included} of {others}")
    cmake = os.path.join(case, "CMakeLists.txt")
    if os.path.exists(cmake):
        text = open(cmake, encoding="utf-8").read()
        for statement in re.findall(r'(?:target_include_directories|include_directories|add_executable|add_library|target_sources)\s*\(([^)]*)\)', text):
            for match in cmake_path.finditer(statement):
                full = os.path.normpath(root + (match.group(1) or "")) if "CURRENT" not in match.group(0) \
                    else os.path.normpath(case + (match.group(1) or ""))
                if not (full == case or full.startswith(case + os.sep)):
                    problems.append(f"{os.path.relpath(cmake, root)} reaches {os.path.relpath(full, root)}: {match.group(0)}")
            if re.search(r'\.\./', statement):
                problems.append(f"{os.path.relpath(cmake, root)} names a path outside its folder: {statement.strip()}")

for problem in problems:
    print("check_case_folders: " + problem)
if problems:
    sys.exit(1)
print(f"check_case_folders: the {len(cases)} case folders build from their own files and the library")
PYTHON
