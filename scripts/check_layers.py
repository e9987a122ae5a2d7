#!/usr/bin/python3
"""Fails when an #include or a CMake target link points up the layer order.

The order, lowest first (README, "Layout"):
  0 framework/core, framework/geometry
  1 systems
  2 the rest of framework/ (world, bundle, planning, ...)
  3 strategies
  4 experiments, api (the public facade, bboe/bboe.h)
  5 cli, python, tests, examples

A file may include, and a target may link, only its own layer or lower ones; with a build
folder, no library may need a symbol that only a higher layer's library defines (a declaration
below and its definition above, which neither includes nor links show). Usage:
  check_layers.py [ROOT [BUILD]]     exit 0 when clean, 1 with one line per violation
"""
import pathlib
import re
import subprocess
import sys

TOP = 5
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.MULTILINE)
LINK = re.compile(r"target_link_libraries\(\s*(\S+)([^)]*)\)", re.DOTALL)
LIBRARY = re.compile(r"add_library\(\s*(\S+)")
SOURCES = (".h", ".cc", ".cpp")


def layer_of(relative_path):
    """The layer of a repository path ("framework/world/world.h"), or None outside every layer."""
    parts = pathlib.PurePosixPath(relative_path).parts
    if not parts:
        return None
    if parts[0] == "framework":
        return 0 if len(parts) > 1 and parts[1] in ("core", "geometry") else 2
    if parts[0] == "bboe":  # the facade's own include path ("bboe/bboe.h")
        return 4
    return {"systems": 1, "strategies": 3, "experiments": 4, "api": 4,
            "cli": TOP, "python": TOP, "tests": TOP, "examples": TOP}.get(parts[0])


def source_files(root):
    for path in sorted(root.rglob("*")):
        relative = path.relative_to(root).as_posix()
        if relative.startswith(("build/", ".git/")) or layer_of(relative) is None:
            continue
        if path.suffix in SOURCES or path.name == "CMakeLists.txt":
            yield relative, path


def include_violations(root):
    for relative, path in source_files(root):
        if path.suffix not in SOURCES:
            continue
        own = layer_of(relative)
        for included in INCLUDE.findall(path.read_text(errors="replace")):
            target = layer_of(included)
            if target is not None and target > own:
                yield f"{relative}: includes {included} (layer {target} above {own})"


def library_layers(root):
    """Each bboe library target: the layer of the CMakeLists.txt that defines it."""
    layers = {}
    for relative, path in source_files(root):
        if path.name == "CMakeLists.txt":
            for name in LIBRARY.findall(path.read_text()):
                layers[name] = layer_of(relative)
    return layers


def link_violations(root):
    layers = library_layers(root)
    for relative, path in source_files(root):
        if path.name != "CMakeLists.txt":
            continue
        own = layer_of(relative)
        for target, arguments in LINK.findall(path.read_text()):
            if target.startswith("${"):  # a test or benchmark helper's own executable: the folder's layer
                target_layer = own
            else:
                target_layer = layers.get(target, own)
            for linked in arguments.split():
                if linked in layers and layers[linked] > target_layer:
                    yield f"{relative}: {target} links {linked} (layer {layers[linked]} above {target_layer})"


def symbols(archive, kind):
    """The (mangled) symbol names an archive defines (kind "defined") or needs ("undefined")."""
    listing = subprocess.run(["nm", f"--{kind}-only", "--format=posix", str(archive)],
                             capture_output=True, text=True, check=True).stdout
    return {line.split()[0] for line in listing.splitlines()
            if line and not line.endswith(":") and len(line.split()) >= 2}


def symbol_violations(build):
    archives = {}
    for archive in sorted(build.rglob("libbboe_*.a")):
        relative = archive.relative_to(build).parent.as_posix()
        if "_deps" in relative or layer_of(relative) is None:
            continue
        archives[archive] = layer_of(relative)
    defined = {archive: symbols(archive, "defined") for archive in archives}
    for archive, own in archives.items():
        needed = symbols(archive, "undefined")
        for other, other_layer in archives.items():
            if other_layer <= own:
                needed -= defined[other]
        for other, other_layer in archives.items():
            for name in sorted(needed & defined[other]) if other_layer > own else []:
                yield (f"{archive.relative_to(build)}: needs {name}, defined only above it in "
                       f"{other.relative_to(build)} (layer {other_layer} above {own})")


def main(argv):
    root = pathlib.Path(argv[1] if len(argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    violations = list(include_violations(root)) + list(link_violations(root))
    if len(argv) > 2:
        violations += list(symbol_violations(pathlib.Path(argv[2])))
    for line in violations:
        print(line)
    if violations:
        print(f"{len(violations)} upward dependencies (see scripts/check_layers.py for the order)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
