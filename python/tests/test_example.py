# examples/python/run_and_plot.py runs; its picture is optional (matplotlib may be missing).
import os
import subprocess
import sys

from conftest import SOURCE_DIR, scenario


def test_the_example_runs_and_its_python_loop_agrees(tmp):
    p = subprocess.run([sys.executable, str(SOURCE_DIR / "examples" / "python" / "run_and_plot.py"),
                        str(scenario("thesis/fig4_3_4.yaml")), "--png", str(tmp / "run.png")],
                       capture_output=True, text=True, timeout=60, env=dict(os.environ))
    assert p.returncode == 0, p.stderr
    assert "fig4_3_4: status 0, reached True" in p.stdout
    assert "max |dq| = 0 rad" in p.stdout
    assert ("wrote" in p.stdout) == (tmp / "run.png").exists()
    assert "wrote" in p.stdout or "matplotlib is not installed" in p.stdout
