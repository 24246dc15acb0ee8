#!/usr/bin/python3
"""Closing the window ends the process whatever runs: opens the desktop application on a mesh
of 2 million faces and closes the window (SUIBOKU_CLOSE_AT_PROGRESS) once its extraction has
loaded the mesh and entered the curvature stage, which checks for Cancel only when it ends; the
process must end with status 0, without sitting out the rest of the extraction. The bound is a
hang check that holds on a machine loaded many times over (CI's busy two cores); how quickly the
window closes on a quiet machine is the benchmarks' business.

    tests/app/exit_while_extracting.py SUIBOKU_BINARY
"""
import os
import struct
import subprocess
import sys
import tempfile
import time

LIMIT_S = 30.0


def write_grid_ply(path, n):
    """A wavy n × n height field as binary PLY: 2 (n - 1)² triangles."""
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\nelement vertex %d\n"
                 "property float x\nproperty float y\nproperty float z\n"
                 "element face %d\nproperty list uchar int vertex_indices\nend_header\n"
                 % (n * n, 2 * (n - 1) ** 2)).encode())
        row = bytearray()
        for i in range(n):
            row.clear()
            for j in range(n):
                x, y = i / (n - 1), j / (n - 1)
                row += struct.pack("<fff", x, y, 0.05 * ((i * 7 + j * 13) % 17) / 17.0)
            f.write(row)
        for i in range(n - 1):
            row.clear()
            for j in range(n - 1):
                a = i * n + j
                row += struct.pack("<Biii", 3, a, a + 1, a + n)
                row += struct.pack("<Biii", 3, a + 1, a + n + 1, a + n)
            f.write(row)


def main():
    binary = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="suiboku-exit-") as work:
        mesh = os.path.join(work, "field.ply")
        write_grid_ply(mesh, 1001)  # 2,000,000 faces
        env = dict(os.environ, QT_QPA_PLATFORM="offscreen", HOME=work,
                   XDG_CONFIG_HOME=work, XDG_DATA_HOME=work,
                   SUIBOKU_CLOSE_AT_PROGRESS="10")  # 10 %: the curvature stage
        proc = subprocess.Popen([binary, mesh], env=env, stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT)
        closed = None
        for line in proc.stdout:  # until the process closes its output, i.e. ends
            print(line.decode(errors="replace"), end="")
            if b"closing the window" in line:
                closed = time.monotonic()
        proc.wait()
        ended = time.monotonic()
        if closed is None:
            print("FAIL: the extraction never reached the curvature stage (status %d)"
                  % proc.returncode)
            return 1
        print("exit status %d, %.2f s after the close" % (proc.returncode, ended - closed))
        if proc.returncode != 0 or ended - closed > LIMIT_S:
            print("FAIL")
            return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
