#!/usr/bin/env python3
"""Runs rotlab's code snippets in the real tools and checks they give the rotation back.

usage: run_snippets.py ROTLAB TOOL WORKDIR      TOOL: scipy | eigen | glm | threejs

For random rotations and rotations at and next to gimbal lock of every Euler default involved,
`ROTLAB convert --quat ... --to code:TOOL --json` gives a snippet; the snippet runs in the tool
(Python + SciPy, g++ with Eigen or GLM, node with three from the npm registry) and each object
it builds (quaternion, Euler form, matrix) must equal the input rotation to 1e-12. The input
rotations and the expected results are computed here, independently of rotlab. Exit 77 (CTest's
skip) with a message when the tool cannot be had on this machine.
"""
import json
import math
import os
import random
import shutil
import subprocess
import sys

SKIP = 77
TOLERANCE = 1e-12


def qmul(a, b):
    aw, ax, ay, az = a
    bw, bx, by, bz = b
    return (aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw)


def axis_quat(axis, angle):
    s = math.sin(angle / 2)
    v = [0.0, 0.0, 0.0]
    v["xyz".index(axis)] = s
    return (math.cos(angle / 2), v[0], v[1], v[2])


def euler_quat(seq, angles):
    """Intrinsic (uppercase) R = R1 R2 R3; extrinsic (lowercase) R = R3 R2 R1."""
    q = (1.0, 0.0, 0.0, 0.0)
    for letter, angle in zip(seq, angles):
        b = axis_quat(letter.lower(), angle)
        q = qmul(q, b) if seq.isupper() else qmul(b, q)
    return q


def matrix(q):
    w, x, y, z = q
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
            [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
            [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)]]


def cases():
    rng = random.Random(20261216)
    out = []
    for _ in range(60):
        g = [rng.gauss(0, 1) for _ in range(4)]
        n = math.sqrt(sum(c * c for c in g))
        out.append(tuple(c / n for c in g))
    # At and next to gimbal lock of each tool's default: ZYX (SciPy, Eigen), xyz (GLM),
    # XYZ (three.js), zxy (Unity), YXZ (Godot).
    for seq in ("ZYX", "xyz", "XYZ", "zxy", "YXZ"):
        for middle in (math.pi / 2, -math.pi / 2, math.pi / 2 - 1e-10, -math.pi / 2 + 3e-8, math.pi / 2 - 1e-5):
            out.append(euler_quat(seq, (0.7, middle, -0.3)))
    out += [(1.0, 0.0, 0.0, 0.0), (0.0, 1.0, 0.0, 0.0), (0.0, 0.0, 0.0, 1.0)]
    return out


# The tool's world from its documentation: native coordinates of the aircraft's nose,
# left wing and fin (three.js follows glTF: +Z front, +Y up, -X right).
NATIVE = {"threejs": ((0, 0, 1), (1, 0, 0), (0, 1, 0))}


def native_matrix(tool, q):
    r = matrix(q)
    if tool not in NATIVE:
        return r
    cols = NATIVE[tool]
    p = [[cols[c][row] for c in range(3)] for row in range(3)]
    pr = [[sum(p[i][k] * r[k][j] for k in range(3)) for j in range(3)] for i in range(3)]
    return [[sum(pr[i][k] * p[j][k] for k in range(3)) for j in range(3)] for i in range(3)]


def snippet(rotlab, q, tool, frame):
    text = "%r,%r,%r,%r" % q
    out = subprocess.run([rotlab, "convert", "--quat=" + text, "--to", "code:" + tool, "--frame", frame, "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["code"][tool]


def matrix_error(a, b):
    return max(abs(a[i][j] - b[i][j]) for i in range(3) for j in range(3))


def check(label, got_matrices, expected):
    bad = 0
    for name, m in got_matrices.items():
        err = matrix_error(m, expected)
        if not err <= TOLERANCE:
            print("FAIL %s %s: matrix differs by %.3g" % (label, name, err))
            bad += 1
    return bad


def quat_rows(w, x, y, z):
    return matrix((w, x, y, z))


def run_scipy(rotlab, work):
    try:
        import scipy.spatial.transform  # noqa: F401
    except ImportError as e:
        print("SKIPPED: SciPy is not installed (%s); scripts/install-deps.sh installs python3-scipy" % e)
        return SKIP
    bad = 0
    for i, q in enumerate(cases()):
        code = snippet(rotlab, q, "scipy", "same")
        ns = {}
        exec(code, ns)
        x, y, z, w = ns["r"].as_quat()
        bad += check("case %d" % i, {"r": quat_rows(w, x, y, z), "r_euler": ns["r_euler"].as_matrix().tolist(),
                                     "r_matrix": ns["r_matrix"].as_matrix().tolist()}, matrix(q))
    return 1 if bad else 0


CPP_PRINT = {
    "eigen": ('std::printf("%.17g %.17g %.17g %.17g\\n", q.w(), q.x(), q.y(), q.z());'
              'std::printf("%.17g %.17g %.17g %.17g\\n", q_euler.w(), q_euler.x(), q_euler.y(), q_euler.z());'
              'for (int r = 0; r < 3; ++r) for (int c = 0; c < 3; ++c) std::printf("%.17g ", m(r, c));'
              'std::printf("\\n");'),
    "glm": ('std::printf("%.17g %.17g %.17g %.17g\\n", q.w, q.x, q.y, q.z);'
            'std::printf("%.17g %.17g %.17g %.17g\\n", q_euler.w, q_euler.x, q_euler.y, q_euler.z);'
            'for (int r = 0; r < 3; ++r) for (int c = 0; c < 3; ++c) std::printf("%.17g ", m[c][r]);'
            'std::printf("\\n");'),
}


def run_cpp(rotlab, tool, work):
    compiler = shutil.which("g++") or shutil.which("c++")
    if not compiler:
        print("SKIPPED: no C++ compiler")
        return SKIP
    includes, blocks = [], []
    qs = cases()
    for q in qs:
        lines = snippet(rotlab, q, tool, "same").splitlines()
        head = [l for l in lines if l.startswith("#include")]
        body = [l for l in lines if not l.startswith("#include")]
        # The contract: the #include lines come first.
        assert lines[:len(head)] == head, "includes are not first"
        includes += [h for h in head if h not in includes]
        blocks.append("{\n" + "\n".join(body) + "\n" + CPP_PRINT[tool] + "\n}")
    source = os.path.join(work, tool + "_snippets.cpp")
    with open(source, "w") as f:
        f.write("\n".join(includes) + "\n#include <cstdio>\nint main() {\n" + "\n".join(blocks) + "\nreturn 0;\n}\n")
    exe = os.path.join(work, tool + "_snippets")
    subprocess.run([compiler, "-std=c++17", "-O0", "-I/usr/include/eigen3", source, "-o", exe], check=True)
    out = subprocess.run([exe], check=True, capture_output=True, text=True).stdout.split("\n")
    bad = 0
    for i, q in enumerate(qs):
        qa = [float(v) for v in out[3 * i].split()]
        qe = [float(v) for v in out[3 * i + 1].split()]
        m = [float(v) for v in out[3 * i + 2].split()]
        bad += check("case %d" % i, {"q": quat_rows(*qa), "q_euler": quat_rows(*qe),
                                     "m": [m[0:3], m[3:6], m[6:9]]}, matrix(q))
    return 1 if bad else 0


def run_threejs(rotlab, work):
    node = shutil.which("node")
    npm = shutil.which("npm")
    if not node or not npm:
        print("SKIPPED: node and npm are needed for the three.js snippets")
        return SKIP
    if not os.path.isdir(os.path.join(work, "node_modules", "three")):
        r = subprocess.run([npm, "install", "--no-audit", "--no-fund", "--silent", "--prefix", work, "three"],
                           capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            print("SKIPPED: cannot install three from the npm registry: " + (r.stderr.strip() or r.stdout.strip()))
            return SKIP
    qs = cases()
    blocks = []
    for frame in ("same", "native"):
        for q in qs:
            lines = snippet(rotlab, q, "threejs", frame).splitlines()
            assert lines[0] == "import * as THREE from 'three';", lines[0]
            blocks.append("{\n" + "\n".join(lines[1:]) + "\nconst e = m.elements;\n"
                          "out.push([[q.w, q.x, q.y, q.z], [qEuler.w, qEuler.x, qEuler.y, qEuler.z],"
                          " [e[0], e[4], e[8], e[1], e[5], e[9], e[2], e[6], e[10]]]);\n}")
    module = os.path.join(work, "threejs_snippets.mjs")
    with open(module, "w") as f:
        f.write("import * as THREE from 'three';\nconst out = [];\n" + "\n".join(blocks) +
                "\nconsole.log(JSON.stringify(out));\n")
    results = json.loads(subprocess.run([node, module], check=True, capture_output=True, text=True, cwd=work).stdout)
    bad = 0
    for k, (qa, qe, m) in enumerate(results):
        frame = "same" if k < len(qs) else "native"
        q = qs[k % len(qs)]
        expected = matrix(q) if frame == "same" else native_matrix("threejs", q)
        bad += check("case %d (%s)" % (k % len(qs), frame),
                     {"q": quat_rows(*qa), "qEuler": quat_rows(*qe), "m": [m[0:3], m[3:6], m[6:9]]}, expected)
    return 1 if bad else 0


def main():
    if len(sys.argv) != 4:
        print(__doc__)
        return 2
    rotlab, tool, work = sys.argv[1:]
    os.makedirs(work, exist_ok=True)
    if tool == "scipy":
        status = run_scipy(rotlab, work)
    elif tool in CPP_PRINT:
        status = run_cpp(rotlab, tool, work)
    elif tool == "threejs":
        status = run_threejs(rotlab, work)
    else:
        print("unknown tool " + tool)
        return 2
    if status == 0:
        print("%s: every snippet gives the rotation back to %g (%d rotations)" % (tool, TOLERANCE, len(cases())))
    return status


if __name__ == "__main__":
    sys.exit(main())
