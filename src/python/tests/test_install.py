"""`cmake --install` gives a package that imports and finds its bundled data outside the repository."""
import os
import subprocess
import sys

import pytest

from conftest import BUILD_DIR, SCENE

CMAKE = os.environ.get("TRELLIS_CMAKE", "cmake")
INSTALL_DIR = os.environ.get("TRELLIS_PYTHON_INSTALL_DIR",
                             f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages")


@pytest.mark.skipif(not os.path.exists(os.path.join(BUILD_DIR, "cmake_install.cmake")), reason="no build tree")
def test_installed_package_imports_and_generates(tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run([CMAKE, "--install", BUILD_DIR, "--prefix", str(prefix)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    package = prefix / INSTALL_DIR / "trellis"
    assert (package / "__init__.py").is_file() and not (package / "__init__.py").is_symlink()
    assert (package / "data" / "sensors" / "os1-128.yaml").is_file()
    assert (package / "data" / "configs" / "improved.yaml").is_file()
    # Run from an empty folder with only the installed package on the path: the default sensor and
    # the shipped config names come from the package.
    script = ("import trellis; c = trellis.Generator(%r, seed=1)[0]; "
              "s = trellis.Segmenter('improved').segment(c); "
              "print(trellis.__file__, c.shape, int(s.structure.sum()) > 0)" % SCENE)
    env = {"PATH": os.environ.get("PATH", ""), "PYTHONPATH": str(prefix / INSTALL_DIR), "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, cwd=tmp_path, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == [str(package / "__init__.py"), "(128,", "512)", "True"]
