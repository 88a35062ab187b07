#!/usr/bin/env python3
"""Peer benchmark: the PUMA 560's fk / jacobian / mass_matrix / inverse_dynamics built in CasADi, exported to C and
timed beside kingen's generated Rust kernels in one run. Not part of CI; see generated-demo/README.md.

    pip install casadi numpy
    python3 generated-demo/peer/casadi/run.py            # from the workspace root: about 2 minutes (the first run
                                                         # also builds the Rust example twice, a few minutes more)

What it does:
  1. builds the four functions in CasADi SX from kingen/robots/puma560-dyn.toml (model.py) and exports C;
  2. writes three C variants of that code that differ only in trig: CasADi's `sin`/`cos` from libm; each sin/cos
     pair of one angle replaced by one call of kingen's sincos (its C port, from `kingen c`), compiled without
     fp contraction (a `#pragma GCC optimize`, which keeps gcc from inlining it into the contracted CasADi code,
     so it stays a call) while the CasADi code keeps gcc's default contraction; and the same with kingen's
     sincos inlined, for which the whole file is compiled with -ffp-contract=off;
  3. compiles each with `cc -O3 -march=native` (the harness separately, calling CasADi's C API as a user would);
  4. builds `generated-demo`'s `peer_timing` example (release, default target and `-C target-cpu=native`);
  5. writes 2^20 seeded inputs (q in (-3.1, 3.1), qd and qdd in (-2, 2)) to one file every variant reads;
  6. checks every variant's outputs on the first 10,000 inputs against kingen's numeric path (kingen::numeric),
     and kingen's sincos against libm on every input angle; fails loudly past 1e-9 (relative to 1 + |reference|);
  7. times: ROUNDS rounds, each running every variant once (order rotated each round), each run timing every
     kernel REPS times over all 2^20 inputs, pinned to one core with taskset when there is one; prints the
     medians of all runs' per-call times, the ratios, the CPU and the flags.
"""

import argparse
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import time
from pathlib import Path

import casadi as ca
import numpy as np

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
sys.path.insert(0, str(HERE))
import model  # noqa: E402

KERNELS = ["fk", "jacobian", "mass_matrix", "inverse_dynamics"]
CFLAGS = ["-O3", "-march=native"]
# where each output block starts in a check row and its size
BLOCKS = {"fk": (0, 16), "jacobian": (16, 36), "mass_matrix": (52, 36), "inverse_dynamics": (88, 6)}
ROW = 94
TOLERANCE = 1e-9


def sh(cmd, **kw):
    print("+", " ".join(str(c) for c in cmd), flush=True)
    return subprocess.run([str(c) for c in cmd], check=True, **kw)


def kingen_fastmath():
    """The KINGEN_FASTMATH_H block of `kingen c`: kingen's sincos (and atan2) ported to C."""
    out = sh(
        ["cargo", "run", "--quiet", "--release", "-p", "kingen", "--", "c", "puma560-dyn", "--what", "fk"],
        cwd=ROOT,
        capture_output=True,
        text=True,
    ).stdout
    start = out.index("#ifndef KINGEN_FASTMATH_H")
    end_marker = "#endif /* KINGEN_FASTMATH_H */"
    end = out.index(end_marker) + len(end_marker)
    return out[start:end] + "\n"


STATEMENT = re.compile(r"^\s*(a\d+)=(.*);\s*$")
TRIG = re.compile(r"^(\s*)(a\d+)=(sin|cos)\((a\d+)\);\s*$")


def with_kingen_sincos(code):
    """CasADi's C with every sin(x)/cos(x) of one value taken from one kingen_sincos_f64(x)."""
    lines = code.split("\n")
    version = {}  # variable -> index of the line that last assigned it, within the current function
    groups = {}  # (function, argument, its version) -> [(line index, sin|cos, target)]
    function = 0
    for i, line in enumerate(lines):
        if line.startswith("static int casadi_f") or line.startswith("}"):
            version = {}
            function += 1
        trig = TRIG.match(line)
        if trig:
            groups.setdefault((function, trig.group(4), version.get(trig.group(4), -1)), []).append(
                (i, trig.group(3), trig.group(2))
            )
        stmt = STATEMENT.match(line)
        if stmt:
            version[stmt.group(1)] = i
    pairs = singles = 0
    replaced = {}
    for k, ((_, arg, _), uses) in enumerate(sorted(groups.items(), key=lambda g: g[1][0][0])):
        first = uses[0][0]
        indent = TRIG.match(lines[first]).group(1)
        name = f"ksc{k}"
        replaced[first] = f"{indent}const kingen_sincos64 {name}=kingen_sincos_f64({arg});"
        kinds = {fn for _, fn, _ in uses}
        pairs += "sin" in kinds and "cos" in kinds
        singles += len(kinds) == 1
        for i, fn, target in uses:
            field = "s" if fn == "sin" else "c"
            assign = f"{indent}{target}={name}.{field};"
            replaced[i] = replaced[i] + "\n" + assign if i == first else assign
    # every use keeps its own line (only the value it takes moves to the first use's struct), and the grouping
    # by the argument's last assignment makes every use read the same value: no reordering to check
    out = [replaced.get(i, line) for i, line in enumerate(lines)]
    text = "\n".join(out)
    if re.search(r"\b(sin|cos)\(", text):
        raise RuntimeError("a sin/cos was not replaced")
    return text, pairs, singles


def generate(build, fastmath):
    robot = model.load(ROOT / "kingen/robots/puma560-dyn.toml")
    functions = model.functions(robot)
    for f in functions:
        print(f"  casadi {f.name()}: {f.n_instructions()} instructions, work {f.sz_w()}")
    cg = ca.CodeGenerator("casadi_puma.c", {"with_header": True, "casadi_real": "double", "casadi_int": "long long int"})
    for f in functions:
        cg.add(f)
    cg.generate(str(build) + "/")
    code = (build / "casadi_puma.c").read_text()
    libm_prelude = (
        '#include <math.h>\n'
        'void peer_sincos(double x, double* s, double* c) { *s = sin(x); *c = cos(x); }\n'
        'const char* peer_trig_name(void) { return "libm"; }\n'
    )
    (build / "casadi_libm.c").write_text(libm_prelude + code)
    swapped, pairs, singles = with_kingen_sincos(code)
    print(f"  kingen sincos: {pairs} sin/cos pairs of one angle, {singles} single sin or cos")
    fm = build / "kingen_fastmath.h"
    fm.write_text(fastmath)
    prelude = (
        "/* kingen's sincos must not be contracted into FMAs; the CasADi code below keeps gcc's default. */\n"
        "#ifndef KINGEN_PEER_INLINE\n#pragma GCC push_options\n#pragma GCC optimize(\"fp-contract=off\")\n#endif\n"
        '#include "kingen_fastmath.h"\n'
        "#ifndef KINGEN_PEER_INLINE\n#pragma GCC pop_options\n#endif\n"
        "void peer_sincos(double x, double* s, double* c) {\n"
        "    const kingen_sincos64 sc = kingen_sincos_f64(x);\n    *s = sc.s;\n    *c = sc.c;\n}\n"
        "#ifdef KINGEN_PEER_INLINE\n"
        'const char* peer_trig_name(void) { return "kingen-inline"; }\n'
        "#else\n"
        'const char* peer_trig_name(void) { return "kingen-call"; }\n'
        "#endif\n"
    )
    (build / "casadi_kingen.c").write_text(prelude + swapped)


def compile_c(build):
    cc = os.environ.get("CC", "cc")
    harness = build / "harness.o"
    sh([cc, *CFLAGS, "-std=c99", "-I", build, "-c", HERE / "harness.c", "-o", harness])
    variants = {
        "casadi-libm": ("casadi_libm.c", []),
        "casadi-kingen-call": ("casadi_kingen.c", []),
        "casadi-kingen-inline": ("casadi_kingen.c", ["-DKINGEN_PEER_INLINE", "-ffp-contract=off"]),
    }
    exes = {}
    for name, (src, extra) in variants.items():
        obj = build / f"{name}.o"
        sh([cc, *CFLAGS, *extra, "-I", build, "-c", build / src, "-o", obj])
        exe = build / name
        sh([cc, *CFLAGS, harness, obj, "-o", exe, "-lm"])
        exes[name] = [exe]
    return exes


def build_rust(target, native):
    env = dict(os.environ)
    env["CARGO_TARGET_DIR"] = str(target)
    if native:
        env["RUSTFLAGS"] = (env.get("RUSTFLAGS", "") + " -C target-cpu=native").strip()
    sh(["cargo", "build", "--quiet", "--release", "-p", "generated-demo", "--example", "peer_timing"], cwd=ROOT, env=env)
    return [target / "release/examples/peer_timing"]


def write_inputs(path, n, seed):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-3.1, 3.1, (n, 6))
    qd = rng.uniform(-2.0, 2.0, (n, 6))
    qdd = rng.uniform(-2.0, 2.0, (n, 6))
    np.concatenate([q.ravel(), qd.ravel(), qdd.ravel()]).astype("<f8").tofile(path)


def compare(name, got, want):
    """Max absolute and relative (|d| / (1 + |ref|)) error per kernel; raises past TOLERANCE."""
    report = {}
    for kernel, (start, size) in BLOCKS.items():
        g, w = got[:, start : start + size], want[:, start : start + size]
        if not np.all(np.isfinite(g)):
            raise SystemExit(f"CHECK FAILED: {name} {kernel} has non-finite outputs")
        d = np.abs(g - w)
        report[kernel] = (d.max(), (d / (1 + np.abs(w))).max())
        if report[kernel][1] > TOLERANCE:
            i = int(np.argmax((d / (1 + np.abs(w))).max(axis=1)))
            raise SystemExit(
                f"CHECK FAILED: {name} {kernel}: relative error {report[kernel][1]:.3e} > {TOLERANCE} "
                f"(sample {i}: got {g[i]}, want {w[i]})"
            )
    return report


def cpu_name():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def march(cc):
    try:
        out = subprocess.run([cc, "-march=native", "-Q", "--help=target"], capture_output=True, text=True).stdout
        m = re.search(r"^\s*-march=\s*(\S+)", out, re.M)
        return m.group(1) if m else "?"
    except OSError:
        return "?"


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--rounds", type=int, default=9)
    p.add_argument("--reps", type=int, default=3, help="repetitions of each kernel in one run of a variant")
    p.add_argument("--log2n", type=int, default=20, help="log2 of the number of inputs")
    p.add_argument("--check", type=int, default=10_000, help="how many inputs the check compares")
    p.add_argument("--seed", type=int, default=23)
    p.add_argument("--no-native", action="store_true", help="skip the -C target-cpu=native Rust build")
    p.add_argument("--no-pin", action="store_true", help="do not pin to one core with taskset")
    args = p.parse_args()

    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target")).resolve()
    build = target / "peer-casadi"
    build.mkdir(parents=True, exist_ok=True)
    n = 1 << args.log2n

    print("== CasADi model and C code")
    generate(build, kingen_fastmath())
    print("== compile C")
    variants = compile_c(build)
    print("== build Rust")
    variants["kingen-default"] = build_rust(target, native=False)
    if not args.no_native:
        variants["kingen-native"] = build_rust(build / "native-target", native=True)

    print(f"== inputs: {n} samples, seed {args.seed}")
    inputs = build / "inputs.bin"
    write_inputs(inputs, n, args.seed)

    print(f"== check on the first {args.check} inputs against kingen::numeric")
    rust_numeric = build / "check-numeric.bin"
    checks = {}
    for name, cmd in variants.items():
        out = build / f"check-{name}.bin"
        if name.startswith("kingen"):
            sh([*cmd, "check", inputs, args.check, out, rust_numeric])
        else:
            res = sh([*cmd, "check", inputs, args.check, out], capture_output=True, text=True)
            print("  " + res.stdout.strip())
            _, trig, count, worst, ulp = res.stdout.split()
            if float(worst) > 1e-15 or float(ulp) > 2.0:
                raise SystemExit(f"CHECK FAILED: {name}: sin/cos differ from libm by {worst} ({ulp} ulp)")
            checks[name + " sincos"] = (trig, int(count), float(worst), float(ulp))
        checks[name] = out
    want = np.fromfile(rust_numeric, "<f8").reshape(-1, ROW)
    errors = {}
    for name in variants:
        got = np.fromfile(checks[name], "<f8").reshape(-1, ROW)
        errors[name] = compare(name, got, want)

    pin = [] if args.no_pin or not shutil.which("taskset") or (os.cpu_count() or 1) < 2 else ["taskset", "-c", "1"]
    print(f"== timing: {args.rounds} rounds x {args.reps} repetitions, {n} inputs, {' '.join(pin) or 'not pinned'}")
    samples = {(v, k): [] for v in variants for k in KERNELS}
    names = list(variants)
    started = time.time()
    load_start = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    for r in range(args.rounds):
        order = names[r % len(names) :] + names[: r % len(names)]
        for name in order:
            res = subprocess.run(
                [*pin, *map(str, variants[name]), "time", str(inputs), str(args.reps)],
                check=True,
                capture_output=True,
                text=True,
            )
            for line in res.stdout.split("\n"):
                if line.strip():
                    kernel, ns = line.split()
                    samples[(name, kernel)].append(float(ns))
        print(f"  round {r + 1}/{args.rounds} done ({time.time() - started:.0f} s)", flush=True)

    cc = os.environ.get("CC", "cc")
    gcc = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout.split("\n")[0]
    rustc = subprocess.run(["rustc", "--version"], capture_output=True, text=True).stdout.strip()
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    med = {key: statistics.median(v) for key, v in samples.items()}

    print()
    print(f"CPU: {cpu_name()} (-march=native = {march(cc)}), {os.cpu_count()} logical cores, "
          f"{' '.join(pin) or 'not pinned'}, load average {load_start:.2f} at the start of the timing, {load:.2f} at the end")
    print(f"C: {gcc}, {' '.join(CFLAGS)}; CasADi {ca.__version__}; Rust: {rustc}, --release")
    print(f"{n} inputs, {args.rounds} rounds x {args.reps} repetitions = {args.rounds * args.reps} samples per cell, "
          f"median ns per call [min-max]")
    print()
    columns = [
        ("casadi-libm", "CasADi, libm"),
        ("casadi-kingen-call", "CasADi + kingen sincos (call)"),
        ("casadi-kingen-inline", "CasADi + kingen sincos (inlined, -ffp-contract=off)"),
        ("kingen-default", "kingen Rust (default target)"),
        ("kingen-native", "kingen Rust (target-cpu=native)"),
    ]
    columns = [c for c in columns if c[0] in variants]
    print("| kernel | " + " | ".join(title for _, title in columns) + " |")
    print("| --- |" + " ---: |" * len(columns))
    for k in KERNELS:
        cells = [f"{med[(v, k)]:.1f} [{min(samples[(v, k)]):.1f}-{max(samples[(v, k)]):.1f}]" for v, _ in columns]
        print(f"| {k} | " + " | ".join(cells) + " |")
    print()
    kingens = [v for v, _ in columns if v.startswith("kingen")]
    head = []
    for kv in kingens:
        short = kv.split("-")[1]
        head += [f"libm / kingen {short}", f"sincos call / kingen {short}", f"sincos inlined / kingen {short}"]
    print("| kernel | " + " | ".join(head) + " |")
    print("| --- |" + " ---: |" * len(head))
    for k in KERNELS:
        cells = []
        for kv in kingens:
            for cv in ("casadi-libm", "casadi-kingen-call", "casadi-kingen-inline"):
                cells.append(f"{med[(cv, k)] / med[(kv, k)]:.2f}x")
        print(f"| {k} | " + " | ".join(cells) + " |")
    print()
    print(f"check (first {args.check} inputs vs kingen::numeric), max abs error / max |d|/(1+|ref|):")
    for name in variants:
        print("  " + name + ": " + ", ".join(f"{k} {a:.1e}/{r:.1e}" for k, (a, r) in errors[name].items()))
    for name in variants:
        if name + " sincos" in checks:
            trig, count, worst, ulp = checks[name + " sincos"]
            print(f"  {name}: sin/cos ({trig}) vs libm on {count} angles: max abs {worst:.1e}, {ulp:.2f} ulp")


if __name__ == "__main__":
    main()
