#!/usr/bin/env python3
"""Check the cost model against an independent compiler.

For every shader under the given folders (default: `corpus`) that
glslangValidator compiles to OpenGL SPIR-V (`-G --aml --amb`), optimise it
with `spirv-opt -O`, count the executable instructions of the result, each
weighted by its component count (an OpMatrixTimesVector by the matrix's
size: raw counts are not comparable, a whole mat4 x vec4 is one
instruction), and compare with glint's cost (`glint cost --format json`):
the worst path, the worst path with every loop body counted once (as the
SPIR-V count does), and all the code (every side of every branch, loops
once: what a static instruction count measures). Prints the Spearman rank correlation of each and the
shaders where the ranks differ most, as Markdown.

Usage:
    python3 benches/cost_spirv.py [--glint PATH] [--json OUT] [DIR...]

Standard library only.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
EXTENSIONS = {".vert", ".frag", ".geom", ".comp", ".tesc", ".tese"}

# Instructions that declare rather than execute.
DECLARATIONS = re.compile(
    r"^Op(Type|Constant|SpecConstant|Variable|Decorate|MemberDecorate|Name|MemberName|Label|Function|FunctionEnd|FunctionParameter|Capability|Extension|ExtInstImport|MemoryModel|EntryPoint|ExecutionMode|Source|String|Line|NoLine|ModuleProcessed|Undef|SelectionMerge|LoopMerge)"
)


def components(types: dict[str, tuple[str, list[str]]], type_id: str) -> int:
    kind, args = types.get(type_id, ("", []))
    if kind == "OpTypeVector":
        return int(args[1])
    if kind == "OpTypeMatrix":
        return int(args[1]) * components(types, args[0])
    return 1


def weighted_count(disassembly: str) -> int:
    types: dict[str, tuple[str, list[str]]] = {}
    result_types: dict[str, str] = {}
    lines = []
    for raw in disassembly.splitlines():
        line = raw.strip()
        if not line or line.startswith(";"):
            continue
        m = re.match(r"(%\S+) = (Op\w+)\s*(.*)", line)
        if m:
            rid, op, rest = m.groups()
            args = rest.split()
            if op.startswith("OpType"):
                types[rid] = (op, args)
            elif args:
                result_types[rid] = args[0]
            lines.append((op, rid, args))
        else:
            op = line.split()[0]
            lines.append((op, None, line.split()[1:]))
    total = 0
    for op, rid, args in lines:
        if DECLARATIONS.match(op):
            continue
        if op in ("OpMatrixTimesVector", "OpMatrixTimesMatrix", "OpVectorTimesMatrix"):
            matrix = args[1] if op != "OpVectorTimesMatrix" else args[2]
            total += components(types, result_types.get(matrix, ""))
        elif rid is not None and args:
            total += components(types, args[0])
        else:
            total += 1
    return total


def ranks(values: list[float]) -> list[float]:
    order = sorted(range(len(values)), key=lambda i: values[i])
    out = [0.0] * len(values)
    i = 0
    while i < len(order):
        j = i
        while j + 1 < len(order) and values[order[j + 1]] == values[order[i]]:
            j += 1
        for k in range(i, j + 1):
            out[order[k]] = (i + j) / 2 + 1
        i = j + 1
    return out


def spearman(a: list[float], b: list[float]) -> float:
    ra, rb = ranks(a), ranks(b)
    n = len(a)
    ma, mb = sum(ra) / n, sum(rb) / n
    cov = sum((x - ma) * (y - mb) for x, y in zip(ra, rb))
    va = sum((x - ma) ** 2 for x in ra) ** 0.5
    vb = sum((y - mb) ** 2 for y in rb) ** 0.5
    return cov / (va * vb) if va and vb else float("nan")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--glint", default=str(ROOT / "target/release/glint"))
    parser.add_argument("--json", type=Path, help="also write the rows as JSON")
    parser.add_argument("dirs", nargs="*", default=[str(ROOT / "corpus")])
    args = parser.parse_args()
    for tool in ("glslangValidator", "spirv-opt", "spirv-dis"):
        if subprocess.run(["which", tool], capture_output=True).returncode != 0:
            print(f"{tool} is not installed (apt-get install glslang-tools spirv-tools)", file=sys.stderr)
            return 2
    files = sorted(
        p for d in args.dirs for p in Path(d).rglob("*") if p.suffix in EXTENSIONS and p.is_file()
    )
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for path in files:
            spv = Path(tmp) / "a.spv"
            opt = Path(tmp) / "b.spv"
            if subprocess.run(["glslangValidator", "-G", "--aml", "--amb", "-o", str(spv), str(path)], capture_output=True).returncode != 0:
                continue
            if subprocess.run(["spirv-opt", "-O", str(spv), "-o", str(opt)], capture_output=True).returncode != 0:
                continue
            dis = subprocess.run(["spirv-dis", "--raw-id", str(opt)], capture_output=True, text=True).stdout
            count = weighted_count(dis)
            out = subprocess.run([args.glint, "cost", "--no-config", "--format", "json", "--static", str(path)], capture_output=True, text=True).stdout
            worst_out = subprocess.run([args.glint, "cost", "--no-config", "--format", "json", str(path)], capture_output=True, text=True).stdout
            try:
                static_main = json.loads(out)["files"][0]["main"]["cost"]
                static = static_main["worst"]["total"]
                every = static_main["divergent"]["total"]
                worst = json.loads(worst_out)["files"][0]["main"]["cost"]["worst"]["total"]
            except (KeyError, IndexError, TypeError, json.JSONDecodeError):
                continue
            rows.append({"path": str(path.relative_to(ROOT) if path.is_relative_to(ROOT) else path), "spirv": count, "worst": worst, "static": static, "all": every})
    if len(rows) < 3:
        print("too few shaders compiled to SPIR-V", file=sys.stderr)
        return 1
    spirv = [r["spirv"] for r in rows]
    rho_worst = spearman([r["worst"] for r in rows], spirv)
    rho_static = spearman([r["static"] for r in rows], spirv)
    rho_all = spearman([r["all"] for r in rows], spirv)
    print(f"# Cost model against SPIR-V ({len(rows)} shaders)\n")
    print(f"Spearman rank correlation with the weighted `spirv-opt -O` instruction count:\n")
    print(f"| glint cost | Spearman ρ |\n|---|---:|\n| worst path (loops × trip count) | {rho_worst:.2f} |\n| worst path, each loop body once | {rho_static:.2f} |\n| all code (every side of every branch), each loop body once | {rho_all:.2f} |\n")
    rs, rw = ranks(spirv), ranks([r["all"] for r in rows])
    worst_rows = sorted(rows, key=lambda r: -abs(rs[rows.index(r)] - rw[rows.index(r)]))[:8]
    print("| shader | SPIR-V weighted | glint all code | glint worst, loops once | glint worst | rank gap |\n|---|---:|---:|---:|---:|---:|")
    for r in worst_rows:
        i = rows.index(r)
        print(f"| `{r['path']}` | {r['spirv']} | {r['all']} | {r['static']} | {r['worst']} | {abs(rs[i] - rw[i]):.1f} |")
    if args.json:
        args.json.write_text(json.dumps({"rows": rows, "spearman_worst": rho_worst, "spearman_static": rho_static, "spearman_all": rho_all}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
