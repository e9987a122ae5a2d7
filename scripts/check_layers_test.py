#!/usr/bin/python3
"""check_layers.py passes on the repository and fails on planted upward dependencies."""
import pathlib
import subprocess
import sys
import tempfile
import unittest

HERE = pathlib.Path(__file__).resolve().parent
CHECK = HERE / "check_layers.py"


def run(*args):
    return subprocess.run([sys.executable, str(CHECK), *map(str, args)], capture_output=True, text=True)


def write(root, relative, text):
    path = root / relative
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)


class CheckLayers(unittest.TestCase):
    def test_the_repository_is_clean(self):
        build = sys.argv[1] if len(sys.argv) > 1 else None
        result = run(HERE.parent, *([build] if build else []))
        self.assertEqual(result.returncode, 0, result.stdout)

    def test_a_planted_upward_include_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            write(root, "framework/world/world.h", '#include "framework/core/types.h"\n')
            write(root, "strategies/extender.h", '#include "framework/world/world.h"\n')
            self.assertEqual(run(root).returncode, 0)
            write(root, "framework/world/world.cc", '#include "strategies/extender.h"\n')
            result = run(root)
            self.assertEqual(result.returncode, 1)
            self.assertIn("framework/world/world.cc: includes strategies/extender.h", result.stdout)

    def test_a_planted_upward_link_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            root = pathlib.Path(tmp)
            write(root, "strategies/CMakeLists.txt", "add_library(bboe_strategies STATIC a.cc)\n")
            write(root, "framework/world/CMakeLists.txt",
                  "add_library(bboe_world STATIC w.cc)\ntarget_link_libraries(bboe_world PUBLIC fmt::fmt)\n")
            self.assertEqual(run(root).returncode, 0)
            write(root, "framework/world/CMakeLists.txt",
                  "add_library(bboe_world STATIC w.cc)\ntarget_link_libraries(bboe_world PUBLIC bboe_strategies)\n")
            result = run(root)
            self.assertEqual(result.returncode, 1)
            self.assertIn("bboe_world links bboe_strategies", result.stdout)

    def test_a_declaration_below_defined_above_fails(self):
        with tempfile.TemporaryDirectory() as tmp:
            root, build = pathlib.Path(tmp) / "src", pathlib.Path(tmp) / "build"
            root.mkdir()
            for folder, source in [("framework/planning", "int registry(); int use() { return registry(); }\n"),
                                   ("strategies", "int registry() { return 1; }\n")]:
                (build / folder).mkdir(parents=True)
                subprocess.run(["c++", "-c", "-x", "c++", "-", "-o", str(build / folder / "a.o")],
                               input=source, text=True, check=True)
                name = folder.split("/")[-1]
                subprocess.run(["ar", "rcs", str(build / folder / f"libbboe_{name}.a"), str(build / folder / "a.o")], check=True)
            result = run(root, build)
            self.assertEqual(result.returncode, 1)
            self.assertIn("libbboe_planning.a: needs _Z8registryv", result.stdout)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
