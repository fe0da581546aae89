# Shared fixtures of the Python module's tests (python/CMakeLists.txt registers them as the CTest
# test `python`, which sets IMPNAV_CLI, IMPNAV_SOURCE_DIR, IMPNAV_BUILD_DIR, IMPNAV_TEST_TMP and
# PYTHONPATH).
#
# No test may pass silently: the session fails when fewer tests than MIN_TESTS were collected
# (a file that stopped collecting) or when any test was skipped.
import os
import shutil
import subprocess
from pathlib import Path

import pytest

MIN_TESTS = 15

SOURCE_DIR = Path(os.environ.get("IMPNAV_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("IMPNAV_CLI", str(SOURCE_DIR / "build" / "ci" / "impnav"))
BUILD_DIR = Path(os.environ.get("IMPNAV_BUILD_DIR", SOURCE_DIR / "build" / "ci"))
TMP_ROOT = Path(os.environ.get("IMPNAV_TEST_TMP", "/tmp/impnav-python-tests"))


def pytest_collection_finish(session):
    if len(session.items) < MIN_TESTS:
        raise pytest.UsageError(
            f"only {len(session.items)} tests collected, expected at least {MIN_TESTS}")


def pytest_sessionfinish(session, exitstatus):
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    skipped = reporter.stats.get("skipped", []) if reporter else []
    if skipped and session.exitstatus == 0:
        reporter.write_line(f"FAILED: {len(skipped)} tests were skipped; none may be")
        session.exitstatus = 1


@pytest.fixture
def tmp(request):
    """A fresh folder under the build's test folder for one test."""
    d = TMP_ROOT / request.node.name.replace("[", "_").replace("]", "")
    shutil.rmtree(d, ignore_errors=True)
    d.mkdir(parents=True)
    return d


def cli(*args, stdin=None):
    """Runs the impnav CLI of this build: (status, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], input=stdin, capture_output=True, text=True,
                       timeout=60)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message the CLI prints for bad input (after "impnav: error: "), checking status 2."""
    status, _, err = cli(*args)
    assert status == 2, err
    line = err.strip().splitlines()[-1]
    prefix = "impnav: error: "
    assert line.startswith(prefix), line
    return line[len(prefix):]


def scenario(name):
    return SOURCE_DIR / "scenarios" / name
