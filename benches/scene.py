#!/usr/bin/env python3
"""The scene and cache benchmark: a synthetic project of 10,000 shader files in
2,000 programs, checked cold, warm with nothing changed, and warm after one
include changed; and one program with 64 define permutations of which 8 are
distinct.

Usage:
    python3 benches/scene.py [--glint PATH] [--programs N] [--keep DIR]

Each program is five files made from the corpus' core-profile Phong program
(`corpus/phong-core`): its vertex and fragment shaders (each made distinct by
a comment), a vertex library and a fragment library that both shaders call by
prototype, and a pass-through geometry shader. Every fragment shader includes
one shared file, `shared/common.glsl`, which is the include the third run
changes. The programs are `[[program]]` entries of the project's glint.toml,
so `glint check .` checks every file and links every program.

Prints a Markdown table to stdout. Standard library only.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

GEOM = """#version 330 core
layout(triangles) in;
layout(triangle_strip, max_vertices = 3) out;
in VertexData {
    vec3 eyePosition;
    vec3 normal;
    vec4 colour;
    vec3 specular;
    float shininess;
} vertexIn[];
out VertexData {
    vec3 eyePosition;
    vec3 normal;
    vec4 colour;
    vec3 specular;
    float shininess;
} vertexOut;
void main() {
    for (int i = 0; i < 3; i++) {
        vertexOut.eyePosition = vertexIn[i].eyePosition;
        vertexOut.normal = vertexIn[i].normal;
        vertexOut.colour = vertexIn[i].colour;
        vertexOut.specular = vertexIn[i].specular;
        vertexOut.shininess = vertexIn[i].shininess;
        gl_Position = gl_in[i].gl_Position;
        EmitVertex();
    }
    EndPrimitive();
}
"""

VERT_LIB = """#version 330 core
// program {n}: a vertex library
vec3 scaleNormal(vec3 n) {{ return normalize(n) * {scale}; }}
"""

FRAG_LIB = """#version 330 core
// program {n}: a fragment library
vec3 toneMap(vec3 c) {{ return c / (c + vec3({scale})); }}
"""

COMMON = """// shared by every fragment shader of the project
const float COMMON_GAMMA = 2.2;
"""


def with_after_version(text: str, lines: str) -> str:
    first, rest = text.split("\n", 1)
    return f"{first}\n{lines}\n{rest}"


def generate(root: Path, programs: int) -> int:
    vert = (ROOT / "corpus/phong-core/phong.vert").read_text()
    frag = (ROOT / "corpus/phong-core/phong.frag").read_text()
    (root / "shared").mkdir(parents=True)
    (root / "shared/common.glsl").write_text(COMMON)
    config = []
    files = 1
    for n in range(programs):
        d = root / f"p{n:04d}"
        d.mkdir()
        (d / "main.vert").write_text(
            with_after_version(vert, f"// program {n}\nvec3 scaleNormal(vec3 n);")
            .replace("void main()\n{", "void main()\n{\n    vec3 unusedScaled = scaleNormal(vec3(1.0));", 1)
        )
        (d / "main.frag").write_text(
            with_after_version(
                frag,
                f"#extension GL_GOOGLE_include_directive : require\n#include \"../shared/common.glsl\"\n// program {n}\nvec3 toneMap(vec3 c);",
            ).replace("void main()\n{", "void main()\n{\n    vec3 mapped = toneMap(vec3(COMMON_GAMMA));", 1)
        )
        (d / "lib.vert").write_text(VERT_LIB.format(n=n, scale=1.0 + n / 1000))
        (d / "lib.frag").write_text(FRAG_LIB.format(n=n, scale=1.0 + n / 1000))
        (d / "main.geom").write_text(GEOM)
        files += 5
        config.append(
            f'[[program]]\nname = "p{n:04d}"\nshaders = ["p{n:04d}/main.vert", "p{n:04d}/lib.vert", "p{n:04d}/main.geom", "p{n:04d}/main.frag", "p{n:04d}/lib.frag"]\n'
        )
    # The shared include sits beside the program folders: the project root is an include root.
    (root / "glint.toml").write_text('include = ["."]\n\n' + "\n".join(config))
    return files


def permutations(root: Path) -> None:
    """One program with six boolean defines (64 sets); only three change the tokens."""
    d = root / "perm"
    d.mkdir()
    (d / "main.vert").write_text(
        "#version 330 core\nin vec3 position;\nout vec3 c;\nvoid main() { c = position; gl_Position = vec4(position, 1.0); }\n"
    )
    (d / "main.frag").write_text(
        """#version 330 core
in vec3 c;
out vec4 color;
void main() {
    vec3 v = c;
#if USE_A
    v *= 2.0;
#endif
#if USE_B
    v += 1.0;
#endif
#if USE_C
    v = sqrt(abs(v));
#endif
    color = vec4(v, 1.0);
}
"""
    )
    sets = []
    names = ["USE_A", "USE_B", "USE_C", "UNUSED_D", "UNUSED_E", "UNUSED_F"]
    for mask in range(64):
        sets.append(
            "{ " + ", ".join(f'{name} = "{(mask >> i) & 1}"' for i, name in enumerate(names)) + " }"
        )
    (root / "perm.toml").write_text(
        '[[program]]\nname = "perm"\nshaders = ["perm/main.vert", "perm/main.frag"]\npermutations = [\n    '
        + ",\n    ".join(sets)
        + "\n]\n"
    )


def run(glint: str, cwd: Path, args: list[str]) -> tuple[float, str]:
    start = time.perf_counter()
    out = subprocess.run([glint, *args], cwd=cwd, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    lines = (out.stdout + out.stderr).strip().splitlines()
    return elapsed, lines[-1] if lines else ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--glint", default=str(ROOT / "target/release/glint"))
    parser.add_argument("--programs", type=int, default=2000)
    parser.add_argument("--keep", type=Path, help="generate into this folder and keep it")
    args = parser.parse_args()
    if not Path(args.glint).is_file():
        print(f"no glint at {args.glint}: run `cargo build --release` first", file=sys.stderr)
        return 2
    root = args.keep or Path(tempfile.mkdtemp(prefix="glint-scene-"))
    if root.exists() and args.keep:
        shutil.rmtree(root)
    root.mkdir(parents=True, exist_ok=True)
    files = generate(root, args.programs)
    permutations(root)
    rows = []
    cold, summary = run(args.glint, root, ["check", "--format", "short", "."])
    rows.append(("cold (empty cache)", cold, summary))
    warm, summary = run(args.glint, root, ["check", "--format", "short", "."])
    rows.append(("warm, nothing changed", warm, summary))
    common = root / "shared/common.glsl"
    common.write_text(COMMON.replace("2.2", "2.4"))
    changed, summary = run(args.glint, root, ["check", "--format", "short", "."])
    rows.append(("warm, the shared include changed", changed, summary))
    again, summary = run(args.glint, root, ["check", "--format", "short", "."])
    rows.append(("warm again", again, summary))
    nocache, summary = run(args.glint, root, ["check", "--no-cache", "--format", "short", "."])
    rows.append(("--no-cache", nocache, summary))
    perm_cold, perm_summary = run(args.glint, root, ["check", "--no-config", "--scene", "perm.toml", "--no-cache", "perm"])
    print(f"# Scene benchmark: {files} files in {args.programs} programs\n")
    print(f"glint: `{args.glint}`; cores: {os.cpu_count()}\n")
    print("| run | wall time (s) | ms per file |")
    print("|---|---:|---:|")
    for name, seconds, _ in rows:
        print(f"| {name} | {seconds:.3f} | {seconds * 1000 / files:.3f} |")
    print(f"\nThe 64-permutation program (`--scene`, no cache): {perm_cold:.3f} s; glint says: {perm_summary!r}")
    out = subprocess.run([args.glint, "check", "--no-config", "--scene", "perm.toml", "--no-cache", "perm"], cwd=root, capture_output=True, text=True).stdout
    for line in out.splitlines():
        if "permutations" in line:
            print(f"`{line}`")
    if not args.keep:
        shutil.rmtree(root)
    return 0


if __name__ == "__main__":
    sys.exit(main())
