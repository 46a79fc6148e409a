"""examples/paper_fig2.py draws the paper's Fig. 2 from the Python API."""
import os
import subprocess
import sys

from conftest import REPO


def test_paper_fig2_example(tmp_path):
    out = tmp_path / "fig2.png"
    env = dict(os.environ, MPLBACKEND="Agg")
    p = subprocess.run([sys.executable, str(REPO / "examples" / "paper_fig2.py"), "--grid", "paper:10", "--out", str(out)],
                       cwd=REPO, env=env, capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and out.stat().st_size > 20000
    # It prints the table it drew: the paper's X2 minimum of the octahedron (2/3).
    line = next(l for l in p.stdout.splitlines() if l.startswith("oct_rot"))
    assert abs(float(line.split()[3]) - 2 / 3) < 0.01
