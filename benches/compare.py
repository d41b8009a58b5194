#!/usr/bin/env python3
"""Time `glint check` against `glslangValidator` on the same shaders.

Usage:
    python3 benches/compare.py [--glint PATH] [--runs N] [--jobs J] DIR...

With no DIR, uses `corpus` and `../shared/corpus-glslang/files`, each one only
if it exists. Relative paths are tried first from the current directory, then
from the repository root (the parent of this script's folder).

Measures wall-clock time of whole processes, exactly as a user or a CI job
would see it. Exit codes are ignored (both tools exit non-zero on invalid
shaders), and so is output. Prints a Markdown report to stdout.

Standard library only.
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

SHADER_EXTENSIONS = {".vert", ".tesc", ".tese", ".geom", ".frag", ".comp"}
REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_DIRS = ["corpus", "../shared/corpus-glslang/files"]
DEFAULT_GLINT = "target/release/glint"
# Per-process limit, so that one hanging run cannot stall the whole bench.
PROCESS_TIMEOUT_SECONDS = 120

timeouts = 0


def resolve(path_text: str) -> Path:
    """Resolve from the current directory first, then from the repo root."""
    path = Path(path_text)
    if path.is_absolute() or path.exists():
        return path
    from_root = REPO_ROOT / path
    return from_root if from_root.exists() else path


def is_glslang_test_folder(directory: Path) -> bool:
    """glslang's Test/ folder compiles files without #version as ES 1.00."""
    parts = directory.resolve().parts
    return len(parts) >= 2 and parts[-2:] == ("corpus-glslang", "files")


def collect_shaders(directory: Path) -> list[Path]:
    """Shader files under `directory`, by stage extension, sorted.

    Skips everything else, including the .out/.txt/.h files in glslang's folder.
    """
    return sorted(
        path
        for path in directory.rglob("*")
        if path.is_file() and path.suffix in SHADER_EXTENSIONS
    )


def run_quietly(command: list[str]) -> float:
    """Run one process, ignore its output and exit code; return wall seconds."""
    global timeouts
    start = time.perf_counter()
    try:
        subprocess.run(
            command,
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
            timeout=PROCESS_TIMEOUT_SECONDS,
            check=False,
        )
    except subprocess.TimeoutExpired:
        timeouts += 1
    return time.perf_counter() - start


def median_seconds(command: list[str], runs: int) -> float:
    run_quietly(command)  # warm-up: page cache, dynamic loader
    return statistics.median(run_quietly(command) for _ in range(runs))


def one_process_per_file(tool: list[str], files: list[Path], workers: int) -> float:
    """Total wall seconds for `tool FILE` once per file, with `workers` at a time.

    workers=1 is a plain sequential loop. workers>1 behaves like
    `xargs -n 1 -P workers`.
    """
    commands = [tool + [str(path)] for path in files]
    start = time.perf_counter()
    if workers <= 1:
        for command in commands:
            run_quietly(command)
    else:
        with ThreadPoolExecutor(max_workers=workers) as pool:
            list(pool.map(run_quietly, commands))
    return time.perf_counter() - start


def output_summary(command: list[str]) -> str:
    """One untimed run: exit code and output size, to spot a stub or a crash."""
    try:
        result = subprocess.run(
            command,
            stdin=subprocess.DEVNULL,
            capture_output=True,
            text=True,
            errors="replace",
            timeout=PROCESS_TIMEOUT_SECONDS,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired) as error:
        return f"untimed check run failed: {error}"
    lines = len(result.stdout.splitlines())
    summary = f"exit code {result.returncode}, {lines} lines of output"
    if result.returncode == 0 and lines == 0:
        summary += " (nothing reported: is this build a stub?)"
    return summary


def glint_check_help(glint: str) -> str:
    try:
        result = subprocess.run(
            [glint, "check", "--help"],
            capture_output=True,
            text=True,
            timeout=30,
            check=False,
        )
    except (OSError, subprocess.TimeoutExpired):
        return ""
    return result.stdout + result.stderr


def first_line_of(command: list[str]) -> str:
    try:
        result = subprocess.run(
            command, capture_output=True, text=True, timeout=30, check=False
        )
    except (OSError, subprocess.TimeoutExpired):
        return "unknown"
    lines = (result.stdout + result.stderr).strip().splitlines()
    return lines[0].strip() if lines else "unknown"


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def cpu_count() -> int:
    # Same as `nproc`: the CPUs this process may run on, not those installed.
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


def milliseconds(seconds: float | None) -> str:
    return "n/a" if seconds is None else f"{seconds * 1000:.1f} ms"


def ratio(glint_seconds: float | None, glslang_seconds: float | None) -> str:
    if not glint_seconds or glslang_seconds is None:
        return "n/a"
    return f"{glslang_seconds / glint_seconds:.2f}×"


def pick_small_file(directories: list[Path], files_by_dir: dict[Path, list[Path]]) -> Path | None:
    preferred = sorted(resolve("corpus/passthrough").glob("*.vert"))
    if preferred:
        return preferred[0]
    candidates = [path for directory in directories for path in files_by_dir[directory]]
    return min(candidates, key=lambda path: path.stat().st_size) if candidates else None


def main() -> int:
    parser = argparse.ArgumentParser(
        description="Time glint check against glslangValidator on the same shaders."
    )
    parser.add_argument("--glint", default=DEFAULT_GLINT, help=f"glint binary (default {DEFAULT_GLINT})")
    parser.add_argument("--runs", type=int, default=20, help="runs per tool for the one-file case (default 20)")
    parser.add_argument("--folder-runs", type=int, default=1, help="repetitions of each whole-folder measurement; the median is reported (default 1)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel glslangValidator workers for the parallel row (default 2)")
    parser.add_argument("dirs", nargs="*", metavar="DIR", help="folders of shaders (default: corpus and ../shared/corpus-glslang/files, when they exist)")
    arguments = parser.parse_args()
    runs = max(1, arguments.runs)
    folder_runs = max(1, arguments.folder_runs)
    jobs = max(1, arguments.jobs)

    if arguments.dirs:
        directories = [resolve(text) for text in arguments.dirs]
        missing = [str(directory) for directory in directories if not directory.is_dir()]
        if missing:
            print(f"error: not a directory: {', '.join(missing)}", file=sys.stderr)
            return 2
    else:
        directories = [resolve(text) for text in DEFAULT_DIRS]
        directories = [directory for directory in directories if directory.is_dir()]
    files_by_dir = {directory: collect_shaders(directory) for directory in directories}

    glint_path = resolve(arguments.glint)
    glint = str(glint_path) if glint_path.is_file() and os.access(glint_path, os.X_OK) else None
    glslang = shutil.which("glslangValidator")

    print("# glint vs glslangValidator")
    print()
    print(f"- machine: {cpu_count()} CPUs (nproc), {cpu_model()}, {platform.system()} {platform.release()}")
    print(f"- python: {platform.python_version()}")
    if glint:
        print(f"- glint: `{glint}` ({first_line_of([glint, '--version'])})")
    else:
        print(f"- glint: not found at `{arguments.glint}` (build it with `cargo build --release`); timing glslangValidator only")
    if glslang:
        print(f"- glslangValidator: `{glslang}` ({first_line_of([glslang, '--version'])})")
    else:
        print("- glslangValidator: not found on PATH (`apt-get install glslang-tools`); timing glint only")

    if not glint and not glslang:
        print("\nnothing to time")
        return 1
    if not directories:
        print("\nno folders to time: pass one or more DIR")
        return 1

    glint_base: list[str] = []
    glint_options_for_folders: list[str] = []
    default_version_supported = False
    if glint:
        help_text = glint_check_help(glint)
        glint_base = [glint, "check", "--format", "short"]
        if "--no-cache" in help_text:
            glint_options_for_folders.append("--no-cache")
        default_version_supported = "--default-version" in help_text
        print(f"- glint check options detected: --no-cache {'yes' if '--no-cache' in help_text else 'no'}, --default-version {'yes' if default_version_supported else 'no'}")
    print()

    rows: list[tuple[str, str, str, str]] = []
    legend: list[str] = []

    small = pick_small_file(directories, files_by_dir)
    if small:
        glint_seconds = median_seconds(glint_base + [str(small)], runs) if glint else None
        glslang_seconds = median_seconds([glslang, str(small)], runs) if glslang else None
        rows.append((f"A. one small file, whole process (`{small.name}`)", milliseconds(glint_seconds), milliseconds(glslang_seconds), ratio(glint_seconds, glslang_seconds)))
        legend.append(
            f"**A**: `{small}` ({small.stat().st_size} bytes). glint runs as `glint check --format short FILE` "
            f"and glslang as `glslangValidator FILE`. Each gets one untimed warm-up, then the median of {runs} "
            "runs. This is mostly process start-up."
        )

    for directory in directories:
        files = files_by_dir[directory]
        if not files:
            print(f"note: no shader files in `{directory}`, skipped")
            continue
        label = f"{directory} ({len(files)} files)"
        glint_command = glint_base + glint_options_for_folders
        if is_glslang_test_folder(directory):
            if default_version_supported:
                glint_command = glint_command + ["--default-version", "100es"]
            elif glint:
                print(f"note: `glint check --help` lists no --default-version, so glint reads `{directory}` files without #version with its own default, not ES 1.00 like glslang")
        glint_command = glint_command + [str(directory)]

        glint_seconds = (
            statistics.median(run_quietly(glint_command) for _ in range(folder_runs)) if glint else None
        )
        sequential = parallel = None
        if glslang:
            sequential = statistics.median(one_process_per_file([glslang], files, 1) for _ in range(folder_runs))
            parallel = statistics.median(one_process_per_file([glslang], files, jobs) for _ in range(folder_runs))
        rows.append((f"B1. whole folder, glslang sequential: {label}", milliseconds(glint_seconds), milliseconds(sequential), ratio(glint_seconds, sequential)))
        rows.append((f"B2. whole folder, glslang {jobs} workers: {label}", milliseconds(glint_seconds), milliseconds(parallel), ratio(glint_seconds, parallel)))
        if glint:
            legend.append(
                f"**B, glint column** ({directory.name}): one process, `{' '.join(glint_command[1:])}`. "
                f"glint walks the folder itself and uses every core it has. Untimed check run: {output_summary(glint_command)}."
            )

    if glslang and any(row[0].startswith("B") for row in rows):
        legend.append(
            "**B1, glslangValidator column**: one `glslangValidator FILE` process per shader file, one after another "
            "(one core). glslangValidator cannot check unrelated files in one call, because it links the files it is "
            "given into a single program."
        )
        legend.append(
            f"**B2, glslangValidator column**: the same one-process-per-file runs, {jobs} at a time "
            f"(like `xargs -n 1 -P {jobs}`). This is the fair 'all cores' figure for glslang."
        )
    if folder_runs > 1:
        legend.append(f"Every B figure is the median of {folder_runs} repetitions.")
    legend.append(
        "Shader files are collected recursively by extension (.vert .tesc .tese .geom .frag .comp). "
        "Other files are skipped, such as glslang's .out/.txt/.h. Exit codes and output are ignored."
    )
    legend.append("**ratio** = glslangValidator time ÷ glint time. Above 1× means glint is faster.")

    print("| case | glint | glslangValidator | ratio |")
    print("|---|---:|---:|---:|")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    print()
    for line in legend:
        print(f"- {line}")
    if timeouts:
        print(f"- warning: {timeouts} process(es) hit the {PROCESS_TIMEOUT_SECONDS} s limit and were killed; their time counts as {PROCESS_TIMEOUT_SECONDS} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
