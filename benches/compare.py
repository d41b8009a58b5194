#!/usr/bin/env python3
"""glint against glslangValidator, same files, same run, every core, cold.

Usage:
    python3 benches/compare.py [--glint PATH] [--jobs J] [--batch N]
        [--sizes 1K,10K,...] [--timeout S] [--svg PATH] [--json PATH] [SUITE_DIR...]
    python3 benches/compare.py --replot NUMBERS.json [--svg PATH]

The measures (issue 13):

- **suites**: each shared suite (`../shared/corpus-{glslang,piglit,real,libretro}`
  by default). glint is one process, `check --no-cache --no-config --format
  short` with every file named on the command line, on every core. glslang runs
  `glslangValidator -C -S STAGE [-d] FILE...` with at most `--batch` (200)
  files a process, grouped by stage, `--jobs` processes at a time. Both see
  exactly the same files (those whose extension names a stage). Wall time and
  CPU time (user + system of the children) are reported.
- **one small file as a process**: the median of `--runs` runs of each tool.
- **syntax errors**: a real shader, and the same shader with a few statements
  broken, each checked by one glint process (median of `--runs`).
- **large files**: generated fragment shaders of many small functions, from
  1 KB to 50 MB: glint's preprocess + parse (`glint debug parse`), glint's
  full check, and glslangValidator, each as one process, with peak RSS.

Prints a Markdown report (machine, date) and writes an SVG plot of time
against input size (log-log) drawn by this script; `--json` keeps the raw
numbers. Standard library only.
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import platform
import resource
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent
SHARED = REPO_ROOT.parent / "shared"
DEFAULT_SUITES = ["corpus-glslang", "corpus-piglit", "corpus-real", "corpus-libretro"]
DEFAULT_GLINT = REPO_ROOT / "target" / "release" / "glint"
DEFAULT_SIZES = "1K,10K,100K,1M,4M,16M,50M"
# Extension -> glslangValidator's `-S` word. glint reads the same extensions.
STAGE_BY_EXTENSION = {
    ".vert": "vert", ".vs": "vert",
    ".frag": "frag", ".fs": "frag",
    ".geom": "geom", ".gs": "geom",
    ".comp": "comp", ".cs": "comp",
    ".tesc": "tesc", ".tcs": "tesc",
    ".tese": "tese", ".tes": "tese",
}
# A real shader (97 KB), with and without syntax errors.
SYNTAX_ERROR_FILE = "corpus-libretro/files/crt/shaders/crt-royale/src/crt-royale-mask-resize-vertical.glsl.frag"
TARGETS = {
    "suite": 3.0,  # glslang time / glint time, at least
    "small": 1 / 3,  # glint one-file time / glslang's, at most
    "errors": 2.0,  # with errors / without, at most
    "parse_mbps": 20.0,
    "check_mbps": 5.0,
    "rss_multiple": 30.0,
    "check_50mb_seconds": 15.0,
}


class Timing:
    """One measured process (or group of processes)."""

    def __init__(self, wall: float, cpu: float, rss_kib: int, timed_out: bool, code: int | None):
        self.wall = wall
        self.cpu = cpu
        self.rss_kib = rss_kib
        self.timed_out = timed_out
        self.code = code


def run(command: list[str], timeout: float) -> Timing:
    """Runs one process with output discarded; wall, CPU and peak RSS from wait4."""
    start = time.perf_counter()
    process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    deadline = start + timeout
    timed_out = False
    while True:
        pid, status, usage = os.wait4(process.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            os.killpg(process.pid, 9)
            pid, status, usage = os.wait4(process.pid, 0)
            timed_out = True
            break
        time.sleep(0.002)
    process.returncode = os.waitstatus_to_exitcode(status)
    wall = time.perf_counter() - start
    return Timing(wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss, timed_out, process.returncode)


def median_run(command: list[str], runs: int, timeout: float) -> Timing:
    run(command, timeout)  # warm-up: page cache, dynamic loader
    timings = [run(command, timeout) for _ in range(runs)]
    timings.sort(key=lambda t: t.wall)
    return timings[len(timings) // 2]


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def first_line(command: list[str]) -> str:
    try:
        result = subprocess.run(command, capture_output=True, text=True, timeout=30, check=False)
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    lines = (result.stdout + result.stderr).strip().splitlines()
    return lines[0].strip() if lines else "unknown"


def collect(directory: Path) -> list[Path]:
    return sorted(p for p in directory.rglob("*") if p.is_file() and p.suffix in STAGE_BY_EXTENSION)


def suite_options(name: str) -> tuple[list[str], list[str]]:
    """glint's and glslang's options for a suite: what a file without `#version` is."""
    if name == "corpus-glslang":
        # glslang's own tests: no #version means ES 1.00, glslang's default.
        return ["--default-version", "100es"], []
    return [], ["-d"]


def time_suite(glint: str, glslang: str | None, name: str, files: list[Path], jobs: int, batch: int, timeout: float) -> dict:
    glint_options, glslang_options = suite_options(name)
    command = [glint, "check", "--no-cache", "--no-config", "--format", "short", "--jobs", str(jobs)] + glint_options + [str(f) for f in files]
    glint_timing = run(command, timeout * 10)
    result = {
        "suite": name,
        "files": len(files),
        "bytes": sum(f.stat().st_size for f in files),
        "glint_wall": glint_timing.wall,
        "glint_cpu": glint_timing.cpu,
        "glint_timed_out": glint_timing.timed_out,
    }
    if glslang:
        by_stage: dict[str, list[Path]] = {}
        for f in files:
            by_stage.setdefault(STAGE_BY_EXTENSION[f.suffix], []).append(f)
        commands = []
        for stage, members in sorted(by_stage.items()):
            for index in range(0, len(members), batch):
                chunk = members[index:index + batch]
                commands.append([glslang, "-C", "-S", stage] + glslang_options + [str(f) for f in chunk])
        start = time.perf_counter()
        with ThreadPoolExecutor(max_workers=jobs) as pool:
            timings = list(pool.map(lambda c: run(c, timeout), commands))
        result["glslang_wall"] = time.perf_counter() - start
        result["glslang_cpu"] = sum(t.cpu for t in timings)
        result["glslang_processes"] = len(commands)
    return result


def break_shader(text: str) -> str:
    """The same shader with six statements broken, spread over the file: a `;`
    dropped, a stray token, an unbalanced parenthesis, twice each."""
    lines = text.split("\n")
    statement_lines = [i for i, line in enumerate(lines) if line.rstrip().endswith(";") and "(" in line and not line.lstrip().startswith(("#", "//", "uniform", "in ", "out ", "layout"))]
    if len(statement_lines) < 3:
        statement_lines = [i for i, line in enumerate(lines) if line.rstrip().endswith(";")]
    picks = [statement_lines[len(statement_lines) * k // 7] for k in range(1, 7)]
    for kind, index in enumerate(picks):
        if kind % 3 == 0:
            lines[index] = lines[index].rstrip()[:-1]
        elif kind % 3 == 1:
            lines[index] = lines[index] + " @ ;"
        else:
            lines[index] = lines[index].replace("(", "((", 1)
    return "\n".join(lines)


def generated_shader(size: int) -> str:
    """A fragment shader of about `size` bytes: many small functions,
    each calling the previous one, and a `main` that calls the last."""
    parts = ["#version 450\nlayout(location = 0) out vec4 color;\nfloat f0(float x) { return x; }\n"]
    total = len(parts[0])
    index = 1
    tail_room = 120
    while total + tail_room < size:
        part = f"float f{index}(float x) {{ float y = x * 1.5 + {index % 97}.0; return f{index - 1}(y) * 0.5; }}\n"
        parts.append(part)
        total += len(part)
        index += 1
    parts.append(f"void main() {{ color = vec4(f{index - 1}(gl_FragCoord.x)); }}\n")
    return "".join(parts)


def parse_size(text: str) -> int:
    text = text.strip().upper()
    factor = 1
    if text.endswith("K"):
        factor, text = 1000, text[:-1]
    elif text.endswith("M"):
        factor, text = 1000 * 1000, text[:-1]
    return int(float(text) * factor)


def human_size(size: int) -> str:
    if size >= 995_000:
        return f"{size / 1e6:.3g} MB"
    if size >= 995:
        return f"{size / 1e3:.3g} KB"
    return f"{size} B"


def seconds(value: float | None, timed_out: bool = False) -> str:
    if value is None:
        return "n/a"
    if timed_out:
        return f"> {value:.0f} s (killed)"
    if value < 1:
        return f"{value * 1000:.1f} ms"
    return f"{value:.2f} s"


def check_mark(ok: bool | None) -> str:
    return "n/a" if ok is None else ("yes" if ok else "**no**")


def svg_plot(points: list[dict], path: Path, title: str) -> None:
    """Time against input size, log-log, one polyline per tool."""
    series = [
        ("glint check", "glint_check", "#1f77b4"),
        ("glint preprocess + parse", "glint_parse", "#2ca02c"),
        ("glslangValidator", "glslang", "#d62728"),
    ]
    values = [p[key] for p in points for _, key, _ in series if p.get(key) and not p.get(key + "_timed_out")]
    if not values:
        return
    width, height, left, right, top, bottom = 720, 460, 70, 200, 40, 50
    x_min, x_max = math.log10(min(p["size"] for p in points)), math.log10(max(p["size"] for p in points))
    y_min, y_max = math.floor(math.log10(min(values))), math.ceil(math.log10(max(values)))
    if x_max == x_min:
        x_max += 1
    if y_max == y_min:
        y_max += 1

    def x(size: float) -> float:
        return left + (math.log10(size) - x_min) / (x_max - x_min) * (width - left - right)

    def y(value: float) -> float:
        return height - bottom - (math.log10(value) - y_min) / (y_max - y_min) * (height - top - bottom)

    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" font-size="12">']
    out.append(f'<rect width="{width}" height="{height}" fill="white"/>')
    out.append(f'<text x="{left}" y="22" font-size="14">{title}</text>')
    for exponent in range(y_min, y_max + 1):
        value = 10 ** exponent
        out.append(f'<line x1="{left}" x2="{width - right}" y1="{y(value):.1f}" y2="{y(value):.1f}" stroke="#ddd"/>')
        label = f"{value * 1000:g} ms" if value < 1 else f"{value:g} s"
        out.append(f'<text x="{left - 6}" y="{y(value) + 4:.1f}" text-anchor="end">{label}</text>')
    for p in points:
        out.append(f'<line x1="{x(p["size"]):.1f}" x2="{x(p["size"]):.1f}" y1="{top}" y2="{height - bottom}" stroke="#eee"/>')
        out.append(f'<text x="{x(p["size"]):.1f}" y="{height - bottom + 16}" text-anchor="middle">{human_size(p["size"])}</text>')
    out.append(f'<text x="{(left + width - right) / 2}" y="{height - 12}" text-anchor="middle">input size (one generated fragment shader)</text>')
    for index, (label, key, colour) in enumerate(series):
        measured = [(p["size"], p[key]) for p in points if p.get(key) and not p.get(key + "_timed_out")]
        if measured:
            coordinates = " ".join(f"{x(s):.1f},{y(v):.1f}" for s, v in measured)
            out.append(f'<polyline points="{coordinates}" fill="none" stroke="{colour}" stroke-width="2"/>')
            for s, v in measured:
                out.append(f'<circle cx="{x(s):.1f}" cy="{y(v):.1f}" r="3" fill="{colour}"/>')
        killed = [p["size"] for p in points if p.get(key + "_timed_out")]
        for s in killed:
            out.append(f'<text x="{x(s):.1f}" y="{top + 12}" fill="{colour}" text-anchor="middle">killed</text>')
        legend_y = top + 20 + index * 20
        out.append(f'<line x1="{width - right + 15}" x2="{width - right + 35}" y1="{legend_y}" y2="{legend_y}" stroke="{colour}" stroke-width="2"/>')
        out.append(f'<text x="{width - right + 40}" y="{legend_y + 4}">{label}</text>')
    out.append("</svg>")
    path.write_text("\n".join(out) + "\n")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--glint", default=str(DEFAULT_GLINT))
    parser.add_argument("--jobs", type=int, default=len(os.sched_getaffinity(0)))
    parser.add_argument("--batch", type=int, default=200, help="files per glslangValidator process (default 200)")
    parser.add_argument("--runs", type=int, default=10, help="runs of each one-file measure; the median is kept (default 10)")
    parser.add_argument("--sizes", default=DEFAULT_SIZES, help=f"generated file sizes (default {DEFAULT_SIZES})")
    parser.add_argument("--timeout", type=float, default=120, help="seconds a process may take before it is killed (default 120)")
    parser.add_argument("--svg", default=str(REPO_ROOT / "docs" / "performance.svg"))
    parser.add_argument("--json", default=None, help="also write the raw numbers here")
    parser.add_argument("--skip", default="", help="comma-separated parts to skip: suites,small,errors,large")
    parser.add_argument("--replot", default=None, metavar="JSON", help="only redraw the SVG from the numbers a `--json` run kept")
    parser.add_argument("suites", nargs="*", metavar="SUITE_DIR")
    arguments = parser.parse_args()
    if arguments.replot:
        kept = json.loads(Path(arguments.replot).read_text())
        svg_plot(kept["large"], Path(arguments.svg), f"glint and glslangValidator, time against input size ({kept['date']})")
        return 0
    skip = set(filter(None, arguments.skip.split(",")))
    glint = str(Path(arguments.glint).resolve())
    if not os.access(glint, os.X_OK):
        print(f"error: no glint at `{glint}` (cargo build --release)", file=sys.stderr)
        return 2
    glslang = shutil.which("glslangValidator")
    jobs = max(1, arguments.jobs)
    suites = [Path(s) for s in arguments.suites] or [SHARED / s for s in DEFAULT_SUITES]
    suites = [s for s in suites if s.is_dir()]
    results: dict = {"date": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")}
    results["machine"] = f"{len(os.sched_getaffinity(0))} CPUs (nproc), {cpu_model()}, {platform.system()} {platform.release()}"
    results["glint"] = first_line([glint, "--version"])
    results["glslang"] = first_line([glslang, "--version"]) if glslang else None

    print("# glint vs glslangValidator")
    print()
    print(f"- date: {results['date']}")
    print(f"- machine: {results['machine']}")
    print(f"- glint: `{glint}` ({results['glint']}), {jobs} worker threads, `--no-cache`")
    print(f"- glslangValidator: {results['glslang'] or 'not found on PATH'}, {arguments.batch} files a process, {jobs} processes at a time")
    print()

    if "suites" not in skip:
        rows = []
        for suite in suites:
            files = collect(suite)
            if not files:
                continue
            row = time_suite(glint, glslang, suite.name, files, jobs, arguments.batch, arguments.timeout)
            rows.append(row)
            print(f"  measured {suite.name}", file=sys.stderr)
        results["suites"] = rows
        print("| suite | files | glint wall | glint CPU | glslang wall | glslang CPU | ratio (wall) | ≥ 3× |")
        print("|---|---:|---:|---:|---:|---:|---:|---|")
        for row in rows:
            ratio = row.get("glslang_wall", 0) / row["glint_wall"] if row.get("glslang_wall") else None
            row["ratio"] = ratio
            print(f"| {row['suite']} | {row['files']} | {seconds(row['glint_wall'])} | {seconds(row['glint_cpu'])} | {seconds(row.get('glslang_wall'))} | {seconds(row.get('glslang_cpu'))} | {'n/a' if ratio is None else f'{ratio:.2f}×'} | {check_mark(None if ratio is None else ratio >= TARGETS['suite'])} |")
        print()

    with tempfile.TemporaryDirectory(prefix="glint-compare-") as scratch_name:
        scratch = Path(scratch_name)
        if "small" not in skip:
            small = scratch / "small.vert"
            small.write_text("#version 330 core\nlayout(location = 0) in vec3 position;\nuniform mat4 mvp;\nvoid main() { gl_Position = mvp * vec4(position, 1.0); }\n")
            glint_timing = median_run([glint, "check", "--no-cache", "--no-config", str(small)], arguments.runs, arguments.timeout)
            glslang_timing = median_run([glslang, str(small)], arguments.runs, arguments.timeout) if glslang else None
            results["small"] = {"glint": glint_timing.wall, "glslang": glslang_timing.wall if glslang_timing else None}
            share = glint_timing.wall / glslang_timing.wall if glslang_timing else None
            print(f"One small file (a 4-line vertex shader) as a process, median of {arguments.runs}: glint {seconds(glint_timing.wall)}, glslangValidator {seconds(glslang_timing.wall if glslang_timing else None)}; glint / glslang = {'n/a' if share is None else f'{share:.2f}'} (target ≤ 0.33: {check_mark(None if share is None else share <= TARGETS['small'])})")
            print()

        if "errors" not in skip:
            original = SHARED / SYNTAX_ERROR_FILE
            if original.is_file():
                text = original.read_text()
                clean = scratch / "clean.frag"
                broken = scratch / "broken.frag"
                clean.write_text(text)
                broken.write_text(break_shader(text))
                clean_timing = median_run([glint, "check", "--no-cache", "--no-config", "--jobs", "1", str(clean)], arguments.runs, arguments.timeout)
                broken_timing = median_run([glint, "check", "--no-cache", "--no-config", "--jobs", "1", str(broken)], arguments.runs, arguments.timeout)
                errors_ratio = broken_timing.wall / clean_timing.wall
                results["errors"] = {"file": SYNTAX_ERROR_FILE, "bytes": len(text), "clean": clean_timing.wall, "broken": broken_timing.wall, "ratio": errors_ratio}
                print(f"Syntax errors: `{SYNTAX_ERROR_FILE}` ({len(text):,} bytes) as a process, median of {arguments.runs}: {seconds(clean_timing.wall)} as written, {seconds(broken_timing.wall)} with six statements broken; ratio {errors_ratio:.2f} (target ≤ 2: {check_mark(errors_ratio <= TARGETS['errors'])})")
                print()

        if "large" not in skip:
            points = []
            print("| size | glint preprocess + parse | parse MB/s | glint check | check MB/s | peak RSS / size | glslangValidator |")
            print("|---:|---:|---:|---:|---:|---:|---:|")
            for size_text in arguments.sizes.split(","):
                size = parse_size(size_text)
                path = scratch / f"generated-{size}.frag"
                path.write_text(generated_shader(size))
                size = path.stat().st_size
                runs = 3 if size < 1_000_000 else 1
                parse = median_run([glint, "debug", "parse", str(path)], runs, arguments.timeout) if runs > 1 else run([glint, "debug", "parse", str(path)], arguments.timeout)
                check = median_run([glint, "check", "--no-cache", "--no-config", str(path)], runs, arguments.timeout) if runs > 1 else run([glint, "check", "--no-cache", "--no-config", str(path)], arguments.timeout)
                other = None
                if glslang:
                    other = median_run([glslang, str(path)], runs, arguments.timeout) if runs > 1 else run([glslang, str(path)], arguments.timeout)
                point = {
                    "size": size,
                    "glint_parse": parse.wall, "glint_parse_timed_out": parse.timed_out or parse.code not in (0, 1),
                    "glint_check": check.wall, "glint_check_timed_out": check.timed_out,
                    "glint_check_rss": check.rss_kib * 1024,
                    "glslang": other.wall if other else None, "glslang_timed_out": bool(other and other.timed_out),
                }
                points.append(point)
                megabytes = size / 1e6
                rss_multiple = point["glint_check_rss"] / size
                parse_rate = "n/a" if point["glint_parse_timed_out"] else f"{megabytes / parse.wall:.1f}"
                check_rate = "n/a" if check.timed_out else f"{megabytes / check.wall:.1f}"
                print(f"| {human_size(size)} | {seconds(parse.wall, parse.timed_out)} | {parse_rate} | {seconds(check.wall, check.timed_out)} | {check_rate} | {rss_multiple:.1f}× | {seconds(other.wall if other else None, bool(other and other.timed_out))} |")
                path.unlink()
            results["large"] = points
            print()
            big = [p for p in points if p["size"] >= 1_000_000]
            if big:
                largest = max(big, key=lambda p: p["size"])
                parse_ok = all(not p["glint_parse_timed_out"] and p["size"] / 1e6 / p["glint_parse"] >= TARGETS["parse_mbps"] for p in big)
                check_ok = all(not p["glint_check_timed_out"] and p["size"] / 1e6 / p["glint_check"] >= TARGETS["check_mbps"] for p in big)
                rss_ok = all(p["glint_check_rss"] / p["size"] <= TARGETS["rss_multiple"] for p in big)
                print(f"Files of 1 MB and more: preprocess + parse ≥ 20 MB/s: {check_mark(parse_ok)}; full check ≥ 5 MB/s: {check_mark(check_ok)}; peak RSS ≤ 30× the source: {check_mark(rss_ok)}; the largest ({human_size(largest['size'])}) checked in {seconds(largest['glint_check'], largest['glint_check_timed_out'])} (target < 15 s for 50 MB).")
                print()
            svg_path = Path(arguments.svg)
            svg_path.parent.mkdir(parents=True, exist_ok=True)
            svg_plot(points, svg_path, f"glint and glslangValidator, time against input size ({results['date']})")
            print(f"Plot: `{svg_path}`.")
            print()

    print("Every glint measure is cold (`--no-cache`) and ignores `glint.toml` (`--no-config`). "
          "glslangValidator is batched: one process compiles up to "
          f"{arguments.batch} unrelated files of one stage (`-S`), `-d` making files without `#version` desktop 1.10 "
          "as glint reads them (ES 1.00 for corpus-glslang, both tools). The ratio is glslang's wall time over glint's.")
    if arguments.json:
        Path(arguments.json).write_text(json.dumps(results, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
