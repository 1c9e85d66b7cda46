"""examples/python/kvlcc2_standard.py runs and writes its figures (a smoke test)."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_kvlcc2_standard_example(tmp_path):
    script = os.path.join(SOURCE_DIR, "examples", "python", "kvlcc2_standard.py")
    out = tmp_path / "figures"
    done = subprocess.run([sys.executable, script, str(out)], capture_output=True, text=True,
                          timeout=120, env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    # The four runs' rows and the three figures, non-empty PNG files.
    assert done.stdout.count("zig-zag") == 4 and done.stdout.count("turning circle") == 2
    for name in ("turning.png", "zigzag_10.png", "zigzag_20.png"):
        assert (out / name).stat().st_size > 1000, name
