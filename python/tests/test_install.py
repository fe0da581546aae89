# `cmake --install` puts a working package into <prefix>/lib/python3.X/dist-packages (docs/python.md).
import os
import shutil
import subprocess
import sys

import impnav
from conftest import BUILD_DIR


def test_the_installed_package_imports_and_runs(tmp):
    prefix = tmp / "prefix"
    p = subprocess.run(["cmake", "--install", str(BUILD_DIR), "--prefix", str(prefix)],
                       capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "dist-packages"
    for f in ("__init__.py", "__init__.pyi", "py.typed"):
        assert (site / "impnav" / f).is_file(), f
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    code = ("import impnav; print(impnav.__file__); "
            "print(repr(impnav.inspect('elbow3', [0.3, -0.7, 1.1])['x'][0]))")
    p = subprocess.run([sys.executable, "-c", code], cwd=tmp, env=env, capture_output=True,
                       text=True, timeout=60)
    assert p.returncode == 0, p.stderr
    where, x0 = p.stdout.split()
    assert where.startswith(str(site))
    assert float(x0) == impnav.inspect("elbow3", [0.3, -0.7, 1.1])["x"][0]  # the build tree's
    shutil.rmtree(prefix)
