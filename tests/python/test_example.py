"""examples/table1_fig10.py runs and writes its two PNG files."""

import os
import subprocess
import sys


def test_example_writes_its_figures(tmp_path):
    script = os.path.join(os.environ["GAITCONT_SOURCE_DIR"], "examples", "table1_fig10.py")
    # The full run (four radii, 1/60 m steps) takes about 1.5 s.
    proc = subprocess.run([sys.executable, script, "--out", str(tmp_path),
                           "--params", os.path.join(os.environ["GAITCONT_DATA_DIR"], "params",
                                                    "table1.yaml")],
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "Table I gait" in proc.stdout and "speed = 0.487739388 m/s" in proc.stdout
    assert proc.stdout.count("period_doubling") == 4  # every radius ends its stable range so
    for name in ("table1_gait.png", "fig10_lT.png"):
        path = tmp_path / name
        assert path.exists() and path.stat().st_size > 10000
        assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
