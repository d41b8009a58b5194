#!/usr/bin/env python3
"""Generate rules/builtins/functions.toml and spec_prototypes.txt from the
specification texts in /work/shared/specs (chapter 8, "Built-in Functions").

Deterministic, standard library only.  Usage:
    python3 rules/builtins/gen_functions.py [--specs DIR] [--check]
    (--check writes nothing and exits 1 when a generated file is stale)
Prototype lines are scanned from every language spec (see PROTOTYPES.md);
version ranges come from where each prototype appears; stage, profile,
deprecation and extension facts that the prototype lists cannot carry are
written in the FACTS tables below, each with the spec section it comes from.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
# The shared/ folder beside the checkout (override with --specs DIR).
SPECS = os.path.join(HERE, "..", "..", "..", "shared", "specs")

DESKTOP = [110, 120, 130, 140, 150, 330, 400, 410, 420, 430, 440, 450, 460]
ES = [100, 300, 310, 320]


def spec_file(es, v):
    """(prototype text, kind, section text) for one version."""
    if not es:
        name = "glsl-%d.%02d" % (v // 100, v % 100)
    else:
        name = "essl-%d.%02d" % (v // 100, v % 100)
    if (not es and v == 460) or (es and v == 320):
        p = os.path.join(SPECS, name + ".txt")
        return p, "html", p
    return (os.path.join(SPECS, "nolayout", name + ".nolayout.txt"), "pdf",
            os.path.join(SPECS, name + ".txt"))


def label(es, v):
    return ("GLSL ES %d.%02d" if es else "GLSL %d.%02d") % (v // 100, v % 100)


# ---------------------------------------------------------------- lexicon
SCALARS = "void bool int uint float double atomic_uint".split()
VEC = ["%svec%d" % (p, n) for p in ("", "b", "i", "u", "d") for n in (2, 3, 4)]
MATS = []
for p in ("", "d"):
    for c in (2, 3, 4):
        MATS.append("%smat%d" % (p, c))
        for r in (2, 3, 4):
            MATS.append("%smat%dx%d" % (p, c, r))
GENERIC_NAMES = ("genType genFType genIType genUType genBType genDType mat dmat "
                 "vec ivec uvec bvec dvec gvec4 gvec3 gvec2 gvec").split()
TYPE_RE = re.compile(r"^(?:%s|g?(?:sampler|image|isampler|usampler|iimage|uimage)[0-9A-Za-z]+)$"
                     % "|".join(SCALARS + VEC + MATS + GENERIC_NAMES))
PRECISION = {"highp", "mediump", "lowp"}
MEMQUAL = {"readonly", "writeonly", "coherent", "volatile", "restrict"}
PARAMQUAL = {"in", "out", "inout", "const"}
NOT_NAMES = set(SCALARS + VEC + MATS + GENERIC_NAMES) | {"if", "return", "for", "while", "variables"}
# Vulkan-only (GLSL 4.60 / ESSL 3.20 8.17-8.18 "Subpass-Input Functions"): omitted.
VULKAN_ONLY = {"subpassLoad"}
# Pseudo-code inside descriptions, not builtins (GLSL 4.00+ textureQueryLod text).
NOT_NAMES |= {"ComputeAccessedLod"}
START_RE = re.compile(r"^(?:(?:highp|mediump|lowp)\s+)?([A-Za-z_][A-Za-z0-9_]*)\s+"
                      r"([A-Za-z_][A-Za-z0-9_]*)\s*\(")
PAGE_NOISE = re.compile(r"^(\d+|\d+\s.*|.*Built-in Functions|B\s?U\s?I\s?L\s?T.*|"
                        r"The OpenGL.*Shading Language.*|The OpenGL ES Shading Language|"
                        r"TheOpenGLShadingLanguage|Syntax|Description)$")


def read_lines(path):
    with open(path, encoding="utf-8") as f:
        return f.read().replace("\r\n", "\n").replace("\f", "\n").split("\n")


CH8_START = re.compile(r"^8\.?\s+(Built-[Ii]n Functions|B UILT - IN F UNCTIONS)\s*$")
CH9_START = re.compile(r"^(?:9|10)\.?\s+(?:Shad|S HAD)[A-Za-z ]*$")


def chapter8(lines):
    """(first, end) line indexes of chapter 8; raises LookupError."""
    start = None
    for i, l in enumerate(lines):
        s = l.strip()
        if start is None:
            if CH8_START.match(s) and l == l.lstrip():
                start = i
        elif CH9_START.match(s) and l == l.lstrip():
            return start, i
    raise LookupError("chapter 8 not found")


SECTION_LINE = re.compile(r"^(8\.\s?\d+(?:\.\d+)*)\.?(?:\s+[A-Z][A-Za-z -]*)?\s*$")


def sections_of(lines, lo, hi, layout):
    """[(line index, '8.x.y')] for the headings between lo and hi."""
    out = []
    for i in range(lo, hi):
        l = lines[i]
        if layout:
            m = re.match(r"^(8\.\d+(?:\.\d+)*)\.?\s+[A-Z][a-z]", l)
            if m and ".." not in l and ". ." not in l:
                out.append((i, m.group(1)))
        else:
            m = SECTION_LINE.match(l.strip()) if l == l.lstrip() else None
            if m:
                out.append((i, m.group(1).replace(" ", "")))
    return out


def section_at(secs, i):
    cur = "8"
    for j, s in secs:
        if j <= i:
            cur = s
        else:
            break
    return cur


def balanced(s):
    return s.count("(") > 0 and s.count("(") <= s.count(")")


def norm_type(t):
    return {"genFType": "genType"}.get(t, t)


def parse_params(ptext, image_params):
    """list of param-type lists (several when IMAGE_PARAMS expands), or None."""
    ptext = ptext.strip()
    if ptext in ("", "void"):
        return [[]]
    lists = [[]]
    for raw in ptext.split(","):
        toks = re.findall(r"[A-Za-z_][A-Za-z0-9_]*|\[\s*\d*\s*\]", raw)
        quals = []
        rest = []
        for t in toks:
            if t in PRECISION or t in MEMQUAL or t in ("in", "const"):
                continue
            if t in ("out", "inout") and not rest:
                quals.append(t)
                continue
            rest.append(t)
        if not rest:
            return None
        if rest[0] == "IMAGE_PARAMS":
            if not image_params:
                return None
            lists = [l + ip for l in lists for ip in image_params]
            continue
        ty = norm_type(rest[0])
        if not TYPE_RE.match(ty):
            return None
        arr = "".join(re.sub(r"\s", "", t) for t in rest[1:] if t.startswith("["))
        names = [t for t in rest[1:] if not t.startswith("[")]
        if len(names) > 1:
            return None
        full = " ".join(quals + [ty + arr])
        lists = [l + [full] for l in lists]
    return lists


def optional_variants(ptext):
    """Expand '[, float bias]' style optional trailing parameters."""
    # "[, float bias]"; also "[ int comp]" (comma missing in the 4.60 HTML)
    opt = re.compile(r"(?:,\s*)?\[\s*,?([^\[\]]*[A-Za-z][^\[\]]*)\]")
    m = opt.search(ptext)
    if not m:
        return [(ptext, False)]
    without = ptext[:m.start()] + ptext[m.end():]
    with_ = ptext[:m.start()] + "," + m.group(1) + ptext[m.end():]
    bias = bool(re.search(r"\bbias\b", m.group(1)))
    return (optional_variants(without) +
            [(t, b or bias) for t, b in optional_variants(with_)])


TYPE_WORD = (r"(?:%s|g?(?:sampler|image|isampler|usampler|iimage|uimage)[0-9A-Za-z]+)"
             % "|".join(SCALARS + VEC + MATS + GENERIC_NAMES))
PARAM_IN_PROSE = re.compile(r"((?:(?:out|inout|in|const|highp|mediump|lowp|readonly|writeonly|"
                            r"coherent|volatile|restrict)\s+)*)\b(%s|IMAGE_PARAMS)\b(?:\s+([A-Za-z_]\w*))?"
                            r"(\s*\[\s*\d*\s*\])?" % TYPE_WORD)


def repair_params(ptext):
    """The no-layout text sometimes interleaves a description cell into a
    prototype that spans lines.  Keep, per comma-separated chunk, the last
    'qualifiers type name' group; drop chunks with none; carry a dangling
    out/inout to the next chunk."""
    keep = []
    carry = ""
    for chunk in ptext.split(","):
        ms = list(PARAM_IN_PROSE.finditer(chunk))
        ms = [m for m in ms if m.group(3) or m.group(2) == "IMAGE_PARAMS"]
        if not ms:
            q = re.search(r"\b(out|inout)\s*$", chunk.strip()) or re.match(r"\s*(out|inout)\b", chunk)
            if q:
                carry = q.group(1) + " "
            continue
        m = ms[-1]
        keep.append(carry + m.group(0))
        carry = ""
    return ", ".join(keep)


def image_param_lists(lines, lo, hi):
    out = []
    for i in range(lo, hi):
        if "replaced by one of the following parameter lists" in lines[i] or \
           (lines[i].strip().endswith("following parameter lists:") and "IMAGE_PARAMS" in lines[i - 1]):
            j = i + 1
            while j < hi and not lines[j].strip().startswith("where"):
                s = lines[j].strip()
                if s.startswith("gimage"):
                    pl = parse_params(s, None)
                    if pl:
                        out.append(pl[0])
                j += 1
            break
    return out


def scan(es, v):
    """{(name, returns, params tuple): section} for one spec version."""
    path, kind, layout_path = spec_file(es, v)
    lines = read_lines(path)
    if kind == "html":
        # The HTML conversion sometimes puts two prototypes on one line.
        split = re.compile(r"(?<=\))\s+(?=(?:(?:highp|mediump|lowp)\s+)?[A-Za-z_]\w*\s+[A-Za-z_]\w*\()")
        lines = [part for l in lines for part in (split.split(l) if l == l.lstrip() else [l])]
    lo, hi = chapter8(lines)
    image_params = image_param_lists(lines, lo, hi)
    secs = sections_of(lines, lo, hi, layout=False)
    lay = None
    if kind == "pdf":
        ll = read_lines(layout_path)
        try:
            llo, lhi = chapter8(ll)
        except LookupError:
            llo = lhi = 0
        lsecs = sections_of(ll, llo, lhi, layout=True)
        if lsecs:
            lay = (ll, llo, lhi, lsecs)
    found = {}
    rejected = []
    repaired = []
    i = lo
    while i < hi:
        line = lines[i]
        if kind == "html" and line != line.lstrip():
            i += 1
            continue
        m = START_RE.match(line.strip())
        if not m or not TYPE_RE.match(norm_type(m.group(1))) or m.group(2) in NOT_NAMES \
                or m.group(2) in VULKAN_ONLY:
            i += 1
            continue
        text = line.strip()
        j = i + 1
        while not balanced(text) and j < min(hi, i + 14):
            s = lines[j].strip()
            if s and not PAGE_NOISE.match(s):
                text += " " + s
            j += 1
        if not balanced(text):
            rejected.append(text)
            i += 1
            continue
        name = m.group(2)
        ret = norm_type(m.group(1))
        a = text.index("(")
        depth = 0
        for k in range(a, len(text)):
            depth += {"(": 1, ")": -1}.get(text[k], 0)
            if depth == 0:
                break
        ptext = text[a + 1:k]
        sec = section_at(secs, i)
        if lay:
            ll, llo, lhi, lsecs = lay
            pat = re.compile(r"^\s*(?:(?:highp|mediump|lowp)\s+)?\S+\s+%s\s*\(" % re.escape(name))
            for q in range(llo, lhi):
                if pat.match(ll[q]):
                    if section_at(lsecs, q) != "8":
                        sec = section_at(lsecs, q)
                    break
        ok = False
        for var, bias in optional_variants(ptext):
            pls = parse_params(var, image_params)
            if pls is None:
                pls = parse_params(repair_params(var), image_params)
                if pls is None:
                    continue
                repaired.append("%s %s(%s)  <=  %s" % (ret, name, ", ".join(pls[0]), text))
            for pl in pls:
                found.setdefault((name, ret, tuple(pl)), (sec, bias))
                ok = True
        if not ok:
            rejected.append(text)
        i = j if j > i + 1 else i + 1
    return found, rejected, repaired


# ---------------------------------------------------------------- errata
# Spec text that a later revision of the same prototype list corrects.  The
# scanned prototype (name, returns, params) on the left is read as the one on
# the right (None: dropped).  Each was seen only in the versions named.
ERRATA = {
    # 1.30: "bvec isnan/isinf(genType)", "mix(genType, genType, bvec)"; 1.40+ say genBType
    ("isnan", "bvec", ("genType",)): ("isnan", "genBType", ("genType",)),
    ("isinf", "bvec", ("genType",)): ("isinf", "genBType", ("genType",)),
    ("mix", "genType", ("genType", "genType", "bvec")): ("mix", "genType", ("genType", "genType", "genBType")),
    # 1.30-1.50 list a samplerCubeShadow textureGradOffset; 3.30+ do not (no cube offsets exist)
    ("textureGradOffset", "float", ("samplerCubeShadow", "vec4", "vec3", "vec3", "ivec2")): None,
    # 4.00-4.10 (4.00-4.30 for Offsets): 2DRect gather with vec3 P; 4.20/4.40+ say vec2
    ("textureGather", "gvec4", ("gsampler2DRect", "vec3")): ("textureGather", "gvec4", ("gsampler2DRect", "vec2")),
    ("textureGather", "gvec4", ("gsampler2DRect", "vec3", "int")): ("textureGather", "gvec4", ("gsampler2DRect", "vec2", "int")),
    ("textureGatherOffset", "gvec4", ("gsampler2DRect", "vec3", "ivec2")): ("textureGatherOffset", "gvec4", ("gsampler2DRect", "vec2", "ivec2")),
    ("textureGatherOffset", "gvec4", ("gsampler2DRect", "vec3", "ivec2", "int")): ("textureGatherOffset", "gvec4", ("gsampler2DRect", "vec2", "ivec2", "int")),
    ("textureGatherOffsets", "gvec4", ("gsampler2DRect", "vec3", "ivec2[4]")): ("textureGatherOffsets", "gvec4", ("gsampler2DRect", "vec2", "ivec2[4]")),
    ("textureGatherOffsets", "gvec4", ("gsampler2DRect", "vec3", "ivec2[4]", "int")): ("textureGatherOffsets", "gvec4", ("gsampler2DRect", "vec2", "ivec2[4]", "int")),
    # 1.30-4.10: textureProjGradOffset offsets typed vec2/vec3; 4.20+ ivec2/ivec3
    ("textureProjGradOffset", "float", ("sampler2DShadow", "vec4", "vec2", "vec2", "vec2")): ("textureProjGradOffset", "float", ("sampler2DShadow", "vec4", "vec2", "vec2", "ivec2")),
    ("textureProjGradOffset", "gvec4", ("gsampler2D", "vec3", "vec2", "vec2", "vec2")): ("textureProjGradOffset", "gvec4", ("gsampler2D", "vec3", "vec2", "vec2", "ivec2")),
    ("textureProjGradOffset", "gvec4", ("gsampler2D", "vec4", "vec2", "vec2", "vec2")): ("textureProjGradOffset", "gvec4", ("gsampler2D", "vec4", "vec2", "vec2", "ivec2")),
    ("textureProjGradOffset", "gvec4", ("gsampler3D", "vec4", "vec3", "vec3", "vec3")): ("textureProjGradOffset", "gvec4", ("gsampler3D", "vec4", "vec3", "vec3", "ivec3")),
    # 1.50-4.10: "ivec2 textureSize(gsampler2DMSArray)"; 4.20+ ivec3
    ("textureSize", "ivec2", ("gsampler2DMSArray",)): ("textureSize", "ivec3", ("gsampler2DMSArray",)),
    # 4.00-4.10: samplerCubeArray without g; 4.20+ gsamplerCubeArray
    ("textureSize", "ivec3", ("samplerCubeArray", "int")): ("textureSize", "ivec3", ("gsamplerCubeArray", "int")),
    # 4.30: textureOffset(sampler2DArrayShadow, vec4, vec2 offset [, float bias]); 4.40+ ivec2, no bias
    ("textureOffset", "float", ("sampler2DArrayShadow", "vec4", "vec2")): ("textureOffset", "float", ("sampler2DArrayShadow", "vec4", "ivec2")),
    ("textureOffset", "float", ("sampler2DArrayShadow", "vec4", "vec2", "float")): None,
    # 4.30: textureQueryLevels(gsampler*Shadow); 4.40+ sampler*Shadow
    ("textureQueryLevels", "int", ("gsampler1DShadow",)): ("textureQueryLevels", "int", ("sampler1DShadow",)),
    ("textureQueryLevels", "int", ("gsampler2DShadow",)): ("textureQueryLevels", "int", ("sampler2DShadow",)),
    ("textureQueryLevels", "int", ("gsamplerCubeShadow",)): ("textureQueryLevels", "int", ("samplerCubeShadow",)),
    ("textureQueryLevels", "int", ("gsampler1DArrayShadow",)): ("textureQueryLevels", "int", ("sampler1DArrayShadow",)),
    ("textureQueryLevels", "int", ("gsampler2DArrayShadow",)): ("textureQueryLevels", "int", ("sampler2DArrayShadow",)),
    ("textureQueryLevels", "int", ("gsamplerCubeArrayShadow",)): ("textureQueryLevels", "int", ("samplerCubeArrayShadow",)),
    # 4.00-4.50: texture(gsamplerCubeArrayShadow, vec4, float); 4.60 samplerCubeArrayShadow
    ("texture", "float", ("gsamplerCubeArrayShadow", "vec4", "float")): ("texture", "float", ("samplerCubeArrayShadow", "vec4", "float")),
    # 4.30-4.50: imageSize(gimageRect); 4.60 gimage2DRect
    ("imageSize", "ivec2", ("gimageRect",)): ("imageSize", "ivec2", ("gimage2DRect",)),
}
# 4.50: float-data imageAtomicExchange written with an int return; 4.60 float.
for _ip in (("gimage1D", "int"), ("gimage2D", "ivec2"), ("gimage3D", "ivec3"), ("gimage2DRect", "ivec2"),
            ("gimageCube", "ivec3"), ("gimageBuffer", "int"), ("gimage1DArray", "ivec2"),
            ("gimage2DArray", "ivec3"), ("gimageCubeArray", "ivec3"), ("gimage2DMS", "ivec2", "int"),
            ("gimage2DMSArray", "ivec3", "int")):
    ERRATA[("imageAtomicExchange", "int", _ip + ("float",))] = ("imageAtomicExchange", "float", _ip + ("float",))

# 4.00-4.50 write "genDType refract(genDType I, genDType N, float eta)"; 4.60 writes
# double eta, as glslang's Initialize.cpp does for every version: read as double.
ERRATA[("refract", "genDType", ("genDType", "genDType", "float"))] = \
    ("refract", "genDType", ("genDType", "genDType", "double"))

# Prototypes missing from one spec text although listed before it and in its
# newer source revision: (key, (es, version)) taken as present.
KNOWN_OMISSIONS = [
    # ESSL 3.20 rev 8 HTML lacks it; essl-3.20.rev9-asciidoc.txt lists it.
    (("textureGrad", "gvec4", ("gsampler2DArray", "vec3", "vec2", "vec2")), (True, 320)),
]

DOUBLE_RE = re.compile(r"\b(genDType|double|dvec\d?|dmat\w*)\b")

# ---------------------------------------------------------------- facts
LEGACY_TEX = set()
for _d in ("1D", "2D", "3D"):
    LEGACY_TEX |= {"texture" + _d, "texture%sProj" % _d, "texture%sLod" % _d, "texture%sProjLod" % _d}
LEGACY_TEX |= {"textureCube", "textureCubeLod"}
for _d in ("1D", "2D"):
    LEGACY_TEX |= {"shadow" + _d, "shadow%sProj" % _d, "shadow%sLod" % _d, "shadow%sProjLod" % _d}

STAGES = {  # name -> stages (spec sections cited in the comments of the output)
    "ftransform": ["vertex"],
    "EmitVertex": ["geometry"], "EndPrimitive": ["geometry"],
    "EmitStreamVertex": ["geometry"], "EndStreamPrimitive": ["geometry"],
    "barrier": ["tess-control", "compute"],
    "memoryBarrierShared": ["compute"], "groupMemoryBarrier": ["compute"],
    "textureQueryLod": ["fragment"],
    "interpolateAtCentroid": ["fragment"], "interpolateAtSample": ["fragment"],
    "interpolateAtOffset": ["fragment"],
}
for _n in ("dFdx", "dFdy", "fwidth"):
    for _s in ("", "Fine", "Coarse"):
        STAGES[_n + _s] = ["fragment"]

GPU5 = ["GL_ARB_gpu_shader5"]
EXT_BY_NAME = {
    # ARB_gpu_shader5.txt, "Modify Section 8.3, Common Functions" adds these too.
    "floatBitsToInt": ["GL_ARB_shader_bit_encoding"] + GPU5, "floatBitsToUint": ["GL_ARB_shader_bit_encoding"] + GPU5,
    "intBitsToFloat": ["GL_ARB_shader_bit_encoding"] + GPU5, "uintBitsToFloat": ["GL_ARB_shader_bit_encoding"] + GPU5,
    "fma": GPU5 + ["GL_EXT_gpu_shader5", "GL_OES_gpu_shader5"],
    "frexp": GPU5, "ldexp": GPU5,
    "uaddCarry": GPU5, "usubBorrow": GPU5, "umulExtended": GPU5, "imulExtended": GPU5,
    "bitfieldExtract": GPU5, "bitfieldInsert": GPU5, "bitfieldReverse": GPU5, "bitCount": GPU5,
    "findLSB": GPU5, "findMSB": GPU5,
    # ARB_shading_language_packing.txt, "Modify Section 8.4": the 4x8 forms as well as the 2x16 ones
    "packUnorm4x8": GPU5 + ["GL_ARB_shading_language_packing"],
    "packSnorm4x8": GPU5 + ["GL_ARB_shading_language_packing"],
    "unpackUnorm4x8": GPU5 + ["GL_ARB_shading_language_packing"],
    "unpackSnorm4x8": GPU5 + ["GL_ARB_shading_language_packing"],
    "packUnorm2x16": GPU5 + ["GL_ARB_shading_language_packing"],
    "unpackUnorm2x16": GPU5 + ["GL_ARB_shading_language_packing"],
    "packSnorm2x16": ["GL_ARB_shading_language_packing"], "unpackSnorm2x16": ["GL_ARB_shading_language_packing"],
    "packHalf2x16": ["GL_ARB_shading_language_packing"], "unpackHalf2x16": ["GL_ARB_shading_language_packing"],
    "packDouble2x32": ["GL_ARB_gpu_shader_fp64"], "unpackDouble2x32": ["GL_ARB_gpu_shader_fp64"],
    # GL_ARB_texture_gather: only the forms it lists (ARB_TEXTURE_GATHER below).
    "textureGather": GPU5 + ["GL_EXT_gpu_shader5", "GL_OES_gpu_shader5"],
    "textureGatherOffset": GPU5 + ["GL_EXT_gpu_shader5", "GL_OES_gpu_shader5"],
    "textureGatherOffsets": GPU5 + ["GL_EXT_gpu_shader5", "GL_OES_gpu_shader5"],
    "interpolateAtCentroid": GPU5 + ["GL_OES_shader_multisample_interpolation"],
    "interpolateAtSample": GPU5 + ["GL_OES_shader_multisample_interpolation"],
    "interpolateAtOffset": GPU5 + ["GL_OES_shader_multisample_interpolation"],
    "EmitStreamVertex": GPU5, "EndStreamPrimitive": GPU5,
    "EmitVertex": ["GL_EXT_geometry_shader4", "GL_ARB_geometry_shader4", "GL_EXT_geometry_shader", "GL_OES_geometry_shader"],
    "EndPrimitive": ["GL_EXT_geometry_shader4", "GL_ARB_geometry_shader4", "GL_EXT_geometry_shader", "GL_OES_geometry_shader"],
    "barrier": ["GL_ARB_compute_shader", "GL_ARB_tessellation_shader", "GL_EXT_tessellation_shader",
                "GL_OES_tessellation_shader"],
    "textureQueryLod": ["GL_ARB_texture_query_lod"],
    "textureQueryLevels": ["GL_ARB_texture_query_levels"],
    "textureSamples": ["GL_ARB_shader_texture_image_samples"],
    "imageSamples": ["GL_ARB_shader_texture_image_samples"],
    "imageSize": ["GL_ARB_shader_image_size"],
    "imageLoad": ["GL_ARB_shader_image_load_store"], "imageStore": ["GL_ARB_shader_image_load_store"],
    # ARB_compute_shader.txt, "Modify Section 8.14 (8.13?), Shader Memory Control Functions" table
    "memoryBarrier": ["GL_ARB_shader_image_load_store", "GL_ARB_compute_shader"],
    "memoryBarrierAtomicCounter": ["GL_ARB_compute_shader"], "memoryBarrierBuffer": ["GL_ARB_compute_shader"],
    "memoryBarrierImage": ["GL_ARB_compute_shader"], "memoryBarrierShared": ["GL_ARB_compute_shader"],
    "groupMemoryBarrier": ["GL_ARB_compute_shader"],
    "atomicCounter": ["GL_ARB_shader_atomic_counters"],
    "atomicCounterIncrement": ["GL_ARB_shader_atomic_counters"],
    "atomicCounterDecrement": ["GL_ARB_shader_atomic_counters"],
    "dFdxFine": ["GL_ARB_derivative_control"], "dFdyFine": ["GL_ARB_derivative_control"],
    "fwidthFine": ["GL_ARB_derivative_control"], "dFdxCoarse": ["GL_ARB_derivative_control"],
    "dFdyCoarse": ["GL_ARB_derivative_control"], "fwidthCoarse": ["GL_ARB_derivative_control"],
    "dFdx": ["GL_OES_standard_derivatives"], "dFdy": ["GL_OES_standard_derivatives"],
    "fwidth": ["GL_OES_standard_derivatives"],
    # GL_ARB_shader_group_vote names its functions with an ARB suffix (EXT_ONLY below); the
    # unsuffixed names are GLSL 4.60's.
}
# GL_ARB_shader_atomic_counter_ops names its functions with an ARB suffix (EXT_ONLY below);
# the unsuffixed names are GLSL 4.60's.
for _n in ("Add", "Min", "Max", "And", "Or", "Xor", "Exchange", "CompSwap"):
    EXT_BY_NAME["atomic" + _n] = ["GL_ARB_compute_shader", "GL_ARB_shader_storage_buffer_object"]
    EXT_BY_NAME["imageAtomic" + _n] = ["GL_ARB_shader_image_load_store", "GL_OES_shader_image_atomic"]
EXT_BY_TYPE = [  # (regex on params, extensions)
    # OES/EXT_texture_cube_map_array.txt, "Changes to Section 8.9" (textureSize, texture,
    # textureLod, textureGrad, textureGather) and their image functions (imageLoad,
    # imageStore, imageSize, imageAtomic*); ARB_texture_cube_map_array is below.
    (re.compile(r"CubeArray"), ["GL_EXT_texture_cube_map_array", "GL_OES_texture_cube_map_array"]),
    (re.compile(r"(sampler|image)Buffer"), ["GL_EXT_texture_buffer", "GL_OES_texture_buffer"]),
    (DOUBLE_RE, ["GL_ARB_gpu_shader_fp64"]),
]


# MESA_shader_integer_functions.txt §8.3 and §8.8 bring these single-precision
# and integer functions to GLSL 1.30 / ESSL 3.00 (no double forms).
MESA_INTEGER = {"frexp", "ldexp", "uaddCarry", "usubBorrow", "umulExtended", "imulExtended",
                "bitfieldExtract", "bitfieldInsert", "bitfieldReverse", "bitCount", "findLSB", "findMSB"}


# ARB_texture_cube_map_array.txt, "Add to section 8.7": only textureSize, texture (with
# bias and the shadow compare form), textureLod and textureGrad on cube map arrays.  Its
# textureGather forms come with ARB_texture_gather / ARB_gpu_shader5 (ARB_texture_gather.txt
# §8.7), its image forms with ARB_shader_image_load_store, its query forms with
# ARB_texture_query_lod / ARB_texture_query_levels.  textureSize is written for
# samplerCubeArray only; the i/u forms are kept, as GLSL 4.00 §8.7 writes gsamplerCubeArray.
ARB_CUBE_ARRAY = {"textureSize", "texture", "textureLod", "textureGrad"}
# ARB_texture_gather.txt, "Add to section 8.7": textureGather(gsampler2D/2DArray/Cube/
# CubeArray, coord) and textureGatherOffset(gsampler2D/2DArray, coord, ivec2); no
# component argument, no shadow or rectangle forms (those are ARB_gpu_shader5's).
ARB_TEXTURE_GATHER = {
    ("textureGather", ("gsampler2D", "vec2")), ("textureGather", ("gsampler2DArray", "vec3")),
    ("textureGather", ("gsamplerCube", "vec3")), ("textureGather", ("gsamplerCubeArray", "vec4")),
    ("textureGatherOffset", ("gsampler2D", "vec2", "ivec2")),
    ("textureGatherOffset", ("gsampler2DArray", "vec3", "ivec2")),
}


def extensions_for(name, ret, params):
    out = list(EXT_BY_NAME.get(name, []))
    sig = " ".join((ret,) + params)
    if name in ARB_CUBE_ARRAY and "CubeArray" in sig:
        out += ["GL_ARB_texture_cube_map_array"]
    if (name, tuple(params)) in ARB_TEXTURE_GATHER:
        out += ["GL_ARB_texture_gather"]
    if name in ("texelFetch", "textureSize") and params and params[0] in ("gsampler2DMS", "gsampler2DMSArray"):
        # ARB_texture_multisample.txt and OES_texture_storage_multisample_2d_array.txt, "Add to
        # section 8.7": texelFetch and textureSize on (array) multisample samplers only
        out += ["GL_ARB_texture_multisample"]
        if params[0] == "gsampler2DMSArray":
            out += ["GL_OES_texture_storage_multisample_2d_array"]
    if name in MESA_INTEGER and not DOUBLE_RE.search(sig):
        out += ["GL_MESA_shader_integer_functions"]
    for rx, exts in EXT_BY_TYPE:
        if rx.search(sig):
            out += exts
    if name == "mix" and params and params[-1] == "genBType" and params[0] != "genType" \
            and params[0] != "genDType":
        out += ["GL_EXT_shader_integer_mix"]
    return sorted(set(out))


# Functions that no chapter 8 lists but extensions define (checked against the
# named extension spec text in /work/shared/specs/extensions/).
EXT_ONLY = []


def _ext(names_sigs, exts, spec, desktop=None, es=None, stages=(), removed_in_core=None, deprecated_in=None):
    for name, ret, params in names_sigs:
        EXT_ONLY.append(dict(name=name, returns=ret, params=list(params), stages=list(stages),
                             extensions=exts, spec=spec, desktop_ext=desktop, es_ext=es,
                             removed_in_core=removed_in_core, deprecated_in=deprecated_in))


_ext([("texture2DRect", "vec4", ("sampler2DRect", "vec2")),
      ("texture2DRectProj", "vec4", ("sampler2DRect", "vec3")),
      ("texture2DRectProj", "vec4", ("sampler2DRect", "vec4")),
      ("shadow2DRect", "vec4", ("sampler2DRectShadow", "vec3")),
      ("shadow2DRectProj", "vec4", ("sampler2DRectShadow", "vec4"))],
     ["GL_ARB_texture_rectangle"], "ARB_texture_rectangle.txt", desktop=110)
_grad = [("texture1DGradARB", ("sampler1D", "float", "float", "float")),
         ("texture1DProjGradARB", ("sampler1D", "vec2", "float", "float")),
         ("texture1DProjGradARB", ("sampler1D", "vec4", "float", "float")),
         ("texture2DGradARB", ("sampler2D", "vec2", "vec2", "vec2")),
         ("texture2DProjGradARB", ("sampler2D", "vec3", "vec2", "vec2")),
         ("texture2DProjGradARB", ("sampler2D", "vec4", "vec2", "vec2")),
         ("texture3DGradARB", ("sampler3D", "vec3", "vec3", "vec3")),
         ("texture3DProjGradARB", ("sampler3D", "vec4", "vec3", "vec3")),
         ("textureCubeGradARB", ("samplerCube", "vec3", "vec3", "vec3")),
         ("shadow1DGradARB", ("sampler1DShadow", "vec3", "float", "float")),
         ("shadow1DProjGradARB", ("sampler1DShadow", "vec4", "float", "float")),
         ("shadow2DGradARB", ("sampler2DShadow", "vec3", "vec2", "vec2")),
         ("shadow2DProjGradARB", ("sampler2DShadow", "vec4", "vec2", "vec2")),
         ("texture2DRectGradARB", ("sampler2DRect", "vec2", "vec2", "vec2")),
         ("texture2DRectProjGradARB", ("sampler2DRect", "vec3", "vec2", "vec2")),
         ("texture2DRectProjGradARB", ("sampler2DRect", "vec4", "vec2", "vec2")),
         ("shadow2DRectGradARB", ("sampler2DRectShadow", "vec3", "vec2", "vec2")),
         ("shadow2DRectProjGradARB", ("sampler2DRectShadow", "vec4", "vec2", "vec2"))]
# return types are not written in ARB_shader_texture_lod's list; vec4 as for the Lod forms
_ext([(n, "vec4", p) for n, p in _grad], ["GL_ARB_shader_texture_lod"], "ARB_shader_texture_lod.txt",
     desktop=110)
_ext([("texture2DLodEXT", "vec4", ("sampler2D", "vec2", "float")),
      ("texture2DProjLodEXT", "vec4", ("sampler2D", "vec3", "float")),
      ("texture2DProjLodEXT", "vec4", ("sampler2D", "vec4", "float")),
      ("textureCubeLodEXT", "vec4", ("samplerCube", "vec3", "float"))],
     ["GL_EXT_shader_texture_lod"], "EXT_shader_texture_lod.txt", es=100, stages=["fragment"])
_ext([("texture2DGradEXT", "vec4", ("sampler2D", "vec2", "vec2", "vec2")),
      ("texture2DProjGradEXT", "vec4", ("sampler2D", "vec3", "vec2", "vec2")),
      ("texture2DProjGradEXT", "vec4", ("sampler2D", "vec4", "vec2", "vec2")),
      ("textureCubeGradEXT", "vec4", ("samplerCube", "vec3", "vec3", "vec3"))],
     ["GL_EXT_shader_texture_lod"], "EXT_shader_texture_lod.txt", es=100)
_ext([("texture3D", "vec4", ("sampler3D", "vec3")), ("texture3D", "vec4", ("sampler3D", "vec3", "float")),
      ("texture3DProj", "vec4", ("sampler3D", "vec4")), ("texture3DProj", "vec4", ("sampler3D", "vec4", "float")),
      ("texture3DLod", "vec4", ("sampler3D", "vec3", "float")),
      ("texture3DProjLod", "vec4", ("sampler3D", "vec4", "float"))],
     ["GL_OES_texture_3D"], "OES_texture_3D.txt", es=100)
_ext([("shadow2DEXT", "float", ("sampler2DShadow", "vec3")),
      ("shadow2DProjEXT", "float", ("sampler2DShadow", "vec4"))],
     ["GL_EXT_shadow_samplers"], "EXT_shadow_samplers.txt", es=100)
_ext([("texture2D", "vec4", ("samplerExternalOES", "vec2")),
      ("texture2DProj", "vec4", ("samplerExternalOES", "vec3")),
      ("texture2DProj", "vec4", ("samplerExternalOES", "vec4"))],
     ["GL_OES_EGL_image_external"], "OES_EGL_image_external.txt", es=100)

# OES_EGL_image_external_essl3.txt, "Changes to section 8.8": lookups on samplerExternalOES in ESSL 3.x
# (the bias forms are fragment-only, as every bias form)
_ext([("textureSize", "ivec2", ("samplerExternalOES", "int")),
      ("texture", "vec4", ("samplerExternalOES", "vec2")),
      ("textureProj", "vec4", ("samplerExternalOES", "vec3")),
      ("textureProj", "vec4", ("samplerExternalOES", "vec4")),
      ("texelFetch", "vec4", ("samplerExternalOES", "ivec2", "int"))],
     ["GL_OES_EGL_image_external_essl3"], "OES_EGL_image_external_essl3.txt (its \u00a78.8)", es=300)
_ext([("texture", "vec4", ("samplerExternalOES", "vec2", "float")),
      ("textureProj", "vec4", ("samplerExternalOES", "vec3", "float")),
      ("textureProj", "vec4", ("samplerExternalOES", "vec4", "float"))],
     ["GL_OES_EGL_image_external_essl3"], "OES_EGL_image_external_essl3.txt (its \u00a78.8)", es=300,
     stages=["fragment"])

# ARB_shader_atomic_counter_ops.txt, "Modify Section 8.10, Atomic Counter Functions"
_ext([("atomicCounter%sARB" % _n, "uint", ("atomic_uint", "uint"))
      for _n in ("Add", "Subtract", "Min", "Max", "And", "Or", "Xor", "Exchange")] +
     [("atomicCounterCompSwapARB", "uint", ("atomic_uint", "uint", "uint"))],
     ["GL_ARB_shader_atomic_counter_ops"], "ARB_shader_atomic_counter_ops.txt (its \u00a78.10)",
     desktop=450)
# AMD_shader_trinary_minmax.txt, "Modify Section 8.3, Common Functions"
_ext([(_n, _t, (_t, _t, _t)) for _n in ("min3", "max3", "mid3")
      for _t in ("genType", "genIType", "genUType")],
     ["GL_AMD_shader_trinary_minmax"], "AMD_shader_trinary_minmax.txt (its \u00a78.3)", desktop=430)
# EXT_shader_samples_identical.txt, "Add to the table in section 8.7"
_ext([("textureSamplesIdenticalEXT", "bool", ("gsampler2DMS", "ivec2")),
      ("textureSamplesIdenticalEXT", "bool", ("gsampler2DMSArray", "ivec3"))],
     ["GL_EXT_shader_samples_identical"], "EXT_shader_samples_identical.txt (its \u00a78.7)",
     desktop=450, es=310)

# ARB_shader_group_vote.txt, "Section 8.18, Shader Invocation Group Functions" (every stage)
_ext([(_n, "bool", ("bool",)) for _n in ("anyInvocationARB", "allInvocationsARB", "allInvocationsEqualARB")],
     ["GL_ARB_shader_group_vote"], "ARB_shader_group_vote.txt (its \u00a78.18)", desktop=430)
# ARB_texture_query_lod.txt, "Add to section 8.7": textureQueryLOD (capital LOD; GLSL 4.00 names it
# textureQueryLod, whose rows also name the extension), "only available [in] fragment shaders"
_ext([("textureQueryLOD", "vec2", (_s, _c)) for _s, _c in (
        ("gsampler1D", "float"), ("gsampler2D", "vec2"), ("gsampler3D", "vec3"), ("gsamplerCube", "vec3"),
        ("gsampler1DArray", "float"), ("gsampler2DArray", "vec2"), ("gsamplerCubeArray", "vec3"),
        ("sampler1DShadow", "float"), ("sampler2DShadow", "vec2"), ("samplerCubeShadow", "vec3"),
        ("sampler1DArrayShadow", "float"), ("sampler2DArrayShadow", "vec2"),
        ("samplerCubeArrayShadow", "vec3"))],
     ["GL_ARB_texture_query_lod"], "ARB_texture_query_lod.txt (its \u00a78.7)", desktop=130,
     stages=["fragment"])
# ARB_fragment_shader_interlock.txt, "Add a new section 8.X": fragment shaders only
_ext([("beginInvocationInterlockARB", "void", ()), ("endInvocationInterlockARB", "void", ())],
     ["GL_ARB_fragment_shader_interlock"], "ARB_fragment_shader_interlock.txt (its \u00a78.X)",
     desktop=420, stages=["fragment"])

# EXT_texture_shadow_lod.txt, "Add to section 8.9.2": shadow lookups with bias (fragment only, as every
# bias form), explicit lod and lod with offset on array and cube shadow samplers
_ext([("texture", "float", ("sampler2DArrayShadow", "vec4", "float")),
      ("texture", "float", ("samplerCubeArrayShadow", "vec4", "float", "float")),
      ("textureOffset", "float", ("sampler2DArrayShadow", "vec4", "ivec2", "float"))],
     ["GL_EXT_texture_shadow_lod"], "EXT_texture_shadow_lod.txt (its \u00a78.9.2)", desktop=130, es=300,
     stages=["fragment"])
_ext([("texture", "float", ("sampler2DArrayShadow", "vec4")),
      ("texture", "float", ("samplerCubeArrayShadow", "vec4", "float")),
      ("textureOffset", "float", ("sampler2DArrayShadow", "vec4", "ivec2")),
      ("textureLod", "float", ("sampler2DArrayShadow", "vec4", "float")),
      ("textureLod", "float", ("samplerCubeShadow", "vec4", "float")),
      ("textureLod", "float", ("samplerCubeArrayShadow", "vec4", "float", "float")),
      ("textureLodOffset", "float", ("sampler2DArrayShadow", "vec4", "float", "ivec2"))],
     ["GL_EXT_texture_shadow_lod"], "EXT_texture_shadow_lod.txt (its \u00a78.9.2)", desktop=130, es=300)

# GL_KHR_shader_subgroup.txt, "Add Section 8.18, Shader Invocation Group Functions" (one
# subsection per extension; GLSL 1.40+ / ESSL 3.10+). Enabling any of them also enables
# GL_KHR_shader_subgroup_basic ("implicitly enabled"), so the basic functions name them all.
# subgroupMemoryBarrierShared is "only available in compute shaders".
_SG = "GL_KHR_shader_subgroup_"
# GL_KHR_shader_subgroup_rotate.txt: enabling it also enables _basic.
_SG_ALL = [_SG + _e for _e in ("basic", "vote", "arithmetic", "ballot", "shuffle", "shuffle_relative",
                                "clustered", "quad", "rotate")]
_SG_SPEC = "GL_KHR_shader_subgroup.txt (its \u00a78.18)"
_ext([(_n, "void", ()) for _n in ("subgroupBarrier", "subgroupMemoryBarrier", "subgroupMemoryBarrierBuffer",
                                   "subgroupMemoryBarrierImage")] + [("subgroupElect", "bool", ())],
     _SG_ALL, _SG_SPEC, desktop=140, es=310)
_ext([("subgroupMemoryBarrierShared", "void", ())], _SG_ALL, _SG_SPEC, desktop=140, es=310, stages=["compute"])
_SG_ANY = ("genType", "genIType", "genUType", "genBType", "genDType")
_SG_NUM = ("genType", "genIType", "genUType", "genDType")
_SG_BITS = ("genIType", "genUType", "genBType")
_ext([("subgroupAll", "bool", ("bool",)), ("subgroupAny", "bool", ("bool",))] +
     [("subgroupAllEqual", "bool", (_t,)) for _t in _SG_ANY], [_SG + "vote"], _SG_SPEC, desktop=140, es=310)
_ext([(_n, _t, (_t, "uint")) for _n in ("subgroupBroadcast",) for _t in _SG_ANY] +
     [("subgroupBroadcastFirst", _t, (_t,)) for _t in _SG_ANY] +
     [("subgroupBallot", "uvec4", ("bool",)), ("subgroupInverseBallot", "bool", ("uvec4",)),
      ("subgroupBallotBitExtract", "bool", ("uvec4", "uint"))] +
     [(_n, "uint", ("uvec4",)) for _n in ("subgroupBallotBitCount", "subgroupBallotInclusiveBitCount",
                                          "subgroupBallotExclusiveBitCount", "subgroupBallotFindLSB",
                                          "subgroupBallotFindMSB")],
     [_SG + "ballot"], _SG_SPEC, desktop=140, es=310)
_ext([(_n, _t, (_t, "uint")) for _n in ("subgroupShuffle", "subgroupShuffleXor") for _t in _SG_ANY],
     [_SG + "shuffle"], _SG_SPEC, desktop=140, es=310)
_ext([(_n, _t, (_t, "uint")) for _n in ("subgroupShuffleUp", "subgroupShuffleDown") for _t in _SG_ANY],
     [_SG + "shuffle_relative"], _SG_SPEC, desktop=140, es=310)
_ext([("subgroup" + _p + _o, _t, (_t,)) for _p in ("", "Inclusive", "Exclusive")
      for _o, _ts in (("Add", _SG_NUM), ("Mul", _SG_NUM), ("Min", _SG_NUM), ("Max", _SG_NUM),
                      ("And", _SG_BITS), ("Or", _SG_BITS), ("Xor", _SG_BITS)) for _t in _ts],
     [_SG + "arithmetic"], _SG_SPEC, desktop=140, es=310)
_ext([("subgroupClustered" + _o, _t, (_t, "uint"))
      for _o, _ts in (("Add", _SG_NUM), ("Mul", _SG_NUM), ("Min", _SG_NUM), ("Max", _SG_NUM),
                      ("And", _SG_BITS), ("Or", _SG_BITS), ("Xor", _SG_BITS)) for _t in _ts],
     [_SG + "clustered"], _SG_SPEC, desktop=140, es=310)
_ext([("subgroupQuadBroadcast", _t, (_t, "uint")) for _t in _SG_ANY] +
     [(_n, _t, (_t,)) for _n in ("subgroupQuadSwapHorizontal", "subgroupQuadSwapVertical",
                                 "subgroupQuadSwapDiagonal") for _t in _SG_ANY],
     [_SG + "quad"], _SG_SPEC, desktop=140, es=310)
# GL_KHR_shader_subgroup_rotate.txt, "Add to Section 8.18"
_ext([("subgroupRotate", _t, (_t, "uint")) for _t in _SG_ANY] +
     [("subgroupClusteredRotate", _t, (_t, "uint", "uint")) for _t in _SG_ANY],
     [_SG + "rotate"], "GL_KHR_shader_subgroup_rotate.txt (its \u00a78.18)", desktop=140, es=310)

# GLSL_EXT_demote_to_helper_invocation.txt, "Add a new section 8.X Miscellaneous Functions"
# (the demote statement itself is a keyword: rules/extensions.toml)
_ext([("helperInvocationEXT", "bool", ())], ["GL_EXT_demote_to_helper_invocation"],
     "GLSL_EXT_demote_to_helper_invocation.txt (its \u00a78.X)", desktop=450, es=310, stages=["fragment"])


# GLSL_NV_compute_shader_derivatives.txt (and the KHR version, unmerged-PR text), "Modify
# Section 8.9" (the bias parameter "is optional for fragment and compute shaders"), "Modify
# Section 8.9.1" (textureQueryLod "available only in fragment and compute shaders") and
# "Modify Section 8.13" (derivative functions "are available in both fragment and compute
# shaders"): each such fragment-only row gets a compute-only twin that the extensions bring.
COMPUTE_DERIVATIVES = {"textureQueryLod"} | {_n + _s for _n in ("dFdx", "dFdy", "fwidth")
                                             for _s in ("", "Fine", "Coarse")}
COMPUTE_DERIVATIVE_EXTS = ["GL_KHR_compute_shader_derivatives", "GL_NV_compute_shader_derivatives"]


def compute_derivative_row(row):
    twin = {k: v for k, v in row.items() if k not in ("desktop", "desktop_until", "es", "es_until")}
    twin["stages"] = ["compute"]
    twin["ext_desktop"] = 450
    twin["ext_es"] = 320
    twin["extensions"] = COMPUTE_DERIVATIVE_EXTS
    twin["spec"] = row["spec"] + "; extension GLSL_NV_compute_shader_derivatives.txt (its \u00a78.9, \u00a78.13: compute)"
    return twin


# ---------------------------------------------------------------- build
def collect():
    """{key: {(es, v): (section, bias)}}, plus notes."""
    table = {}
    notes = []
    for es, vs in ((False, DESKTOP), (True, ES)):
        for v in vs:
            found, rejected, repaired = scan(es, v)
            for r in rejected:
                notes.append("%s: prototype not parsed: %s" % (label(es, v), r))
            for key, val in found.items():
                if key in ERRATA:
                    key = ERRATA[key]
                    if key is None:
                        continue
                if es and DOUBLE_RE.search(" ".join((key[1],) + key[2])):
                    notes.append("%s: double-typed prototype dropped (ES has no double): %s %s%s"
                                 % (label(es, v), key[1], key[0], key[2]))
                    continue
                table.setdefault(key, {}).setdefault((es, v), val)
    for key, where in KNOWN_OMISSIONS:
        if key in table and where not in table[key]:
            table[key][where] = table[key][max(w for w in table[key] if w[0] == where[0])]
            notes.append("%s %s%s: missing from %s text, taken as present (see KNOWN_OMISSIONS)"
                         % (key[1], key[0], key[2], label(*where)))
    # GLSL 4.00+ §8.6 (prose): every matrix function also has a double-precision
    # version "where all arguments and return values are double precision".
    mat_fns = {"matrixCompMult", "outerProduct", "transpose", "determinant", "inverse"}

    def dbl(t):
        t = re.sub(r"^mat", "dmat", t)
        t = re.sub(r"^vec", "dvec", t)
        return "double" if t == "float" else t
    for key in sorted(k for k in table if k[0] in mat_fns):
        occ = {w: val for w, val in table[key].items() if not w[0] and w[1] >= 400}
        dkey = (key[0], dbl(key[1]), tuple(dbl(t) for t in key[2]))
        if occ and dkey not in table:
            table[dkey] = {w: (sec, False) for w, (sec, _) in occ.items()}
    # GLSL 4.00+ §8.7 (GLSL 4.60 §8.7) and ARB_gpu_shader_fp64.txt "Modify Section 8.6": in the
    # vector relational functions the placeholder vec stands for "vec2, vec3, vec4, dvec2, dvec3,
    # dvec4"; the prototypes are written with vec only.
    rel_fns = {"lessThan", "lessThanEqual", "greaterThan", "greaterThanEqual", "equal", "notEqual"}
    for key in sorted(k for k in table if k[0] in rel_fns and k[2] == ("vec", "vec")):
        occ = {w: val for w, val in table[key].items() if not w[0] and w[1] >= 400}
        dkey = (key[0], key[1], ("dvec", "dvec"))
        if occ and dkey not in table:
            table[dkey] = {w: (sec, False) for w, (sec, _) in occ.items()}
    return table, notes


def vrange(vs, allv):
    first = min(vs)
    last = max(vs)
    until = None
    if last != allv[-1]:
        until = allv[allv.index(last) + 1]
    gaps = [v for v in allv if first <= v <= last and v not in vs]
    return first, until, gaps


def toml_str(s):
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def toml_list(xs):
    return "[" + ", ".join(toml_str(x) for x in xs) + "]"


def build_rows():
    table, notes = collect()
    rows = []
    for key in sorted(table, key=lambda k: (k[0], k[2], k[1])):
        name, ret, params = key
        occ = table[key]
        dv = sorted(v for (es, v) in occ if not es)
        ev = sorted(v for (es, v) in occ if es)
        bias = any(b for (_, b) in occ.values())
        row = dict(name=name, returns=ret, params=list(params))
        stages = STAGES.get(name, [])
        if bias:
            stages = ["fragment"]
        row["stages"] = stages
        spec = []
        if dv:
            d0, du, gaps = vrange(dv, DESKTOP)
            row["desktop"] = d0
            if du:
                row["desktop_until"] = du
            if gaps:
                notes.append("%s %s%s: absent from the text of GLSL %s (kept: present before and after)"
                             % (ret, name, params, ", ".join(map(str, gaps))))
            spec.append("%s \u00a7%s" % (label(False, d0), occ[(False, d0)][0]))
        if ev:
            e0, eu, gaps = vrange(ev, ES)
            row["es"] = e0
            if eu:
                row["es_until"] = eu
            if gaps:
                notes.append("%s %s%s: absent from the text of GLSL ES %s (kept: present before and after)"
                             % (ret, name, params, ", ".join(map(str, gaps))))
            spec.append("%s \u00a7%s" % (label(True, e0), occ[(True, e0)][0]))
        if name in LEGACY_TEX:
            row["deprecated_in"] = 130
            row["removed_in_core"] = 420
        if name == "ftransform":
            row["deprecated_in"] = 130
            row["removed_in_core"] = 140
        if name.startswith("noise"):
            row["deprecated_in"] = 440
        row["extensions"] = extensions_for(name, ret, params)
        row["spec"] = "; ".join(spec)
        if name in LEGACY_TEX and name.endswith("Lod"):
            # 1.10/1.20 and ES 1.00: "Lod" built-ins only in a vertex shader
            # (fragment with GL_ARB_shader_texture_lod); 1.30+ no stage limit.
            early = dict(row)
            early["stages"] = ["vertex"]
            early["extensions"] = ["GL_ARB_shader_texture_lod"]
            early.pop("deprecated_in", None)
            early.pop("removed_in_core", None)
            if "desktop" in early:
                early["desktop_until"] = 130
            late = None
            if "desktop" in row:
                late = dict(row)
                late.pop("es", None)
                late.pop("es_until", None)
                late["desktop"] = 130
                late["spec"] = "%s \u00a7%s" % (label(False, 130), occ[(False, 130)][0])
            rows.append(early)
            if late:
                rows.append(late)
            continue
        rows.append(row)
        if bias or name in COMPUTE_DERIVATIVES:
            rows.append(compute_derivative_row(row))
    known = {(r["name"], r["returns"], tuple(r["params"])) for r in rows}
    for e in EXT_ONLY:
        key = (e["name"], e["returns"], tuple(e["params"]))
        if key in known:
            # core row exists (e.g. texture3D on desktop): add the extension to the
            # first (earliest) such row and record where the extension reaches
            for r in rows:
                if (r["name"], r["returns"], tuple(r["params"])) == key:
                    r["extensions"] = sorted(set(r["extensions"]) | set(e["extensions"]))
                    if e["es_ext"] and "es" not in r:
                        r["ext_es"] = e["es_ext"]
                    if e["desktop_ext"] and "desktop" not in r:
                        r["ext_desktop"] = e["desktop_ext"]
                    r["spec"] += "; extension " + e["spec"]
                    break
            continue
        row = dict(name=e["name"], returns=e["returns"], params=e["params"], stages=e["stages"])
        row["extensions"] = e["extensions"]
        row["ext_desktop"] = e["desktop_ext"]
        row["ext_es"] = e["es_ext"]
        row["spec"] = "extension " + e["spec"]
        rows.append(row)
    return rows, notes


FIELD_ORDER = ["name", "returns", "params", "stages", "desktop", "desktop_until", "removed_in_core",
               "deprecated_in", "es", "es_until", "ext_desktop", "ext_es", "extensions", "spec"]


def spec_label(s):
    return s.replace("\\u00a7", "\u00a7")


HEADER = """\
# Built-in functions of GLSL (desktop 1.10-4.60) and GLSL ES (1.00-3.20).
# GENERATED by rules/builtins/gen_functions.py from /work/shared/specs (chapter 8
# "Built-in Functions" of every language spec); do not edit by hand: edit the
# generator's tables (ERRATA, KNOWN_OMISSIONS, STAGES, EXT_BY_NAME, EXT_ONLY) and rerun.
#
# One [[function]] row per prototype as the spec writes it (generic type names
# kept) and per version range.  Parameter names are dropped; parameter
# qualifiers kept are "out" and "inout" ("in", "const", precision and memory
# qualifiers such as readonly/writeonly/coherent are dropped).  Optional
# arguments written "[, float bias]" / "[, int comp]" give two rows.  IMAGE_PARAMS
# is expanded into one row per image type the spec lists for that version.
#
# Fields:
#   name, returns, params  the prototype (params: type names, "out T" / "inout T")
#   stages           [] = every stage that exists in that version; else the only stages
#                    (vertex, tess-control, tess-evaluation, geometry, fragment, compute)
#   desktop          first desktop GLSL version whose chapter 8 lists it
#   desktop_until    first desktop version that no longer has it (only legacy "Lod"
#                    rows that are split at 130 because their stage rule changes)
#   removed_in_core  first version whose core profile lacks it (still in compatibility)
#   deprecated_in    version that deprecates it
#   es / es_until    same for GLSL ES
#   ext_desktop / ext_es  only on rows no core spec lists (or lists only on the other
#                    side): the lowest version the extension is written against;
#                    such rows are available only with one of `extensions` enabled
#   extensions       extensions that provide it before its core version (or in other
#                    stages / on the other API); not a requirement inside the core range
#   spec             first spec (and section) that lists it
#
# Stage facts: bias variants are fragment-only in every version ("the bias parameter
# is not accepted in a vertex shader" / "in any other shader stage", texture section);
# in 1.10/1.20 and ES 1.00 the legacy *Lod functions are vertex-only ("The built-ins
# suffixed with Lod are allowed only in a vertex shader"; fragment needs
# GL_ARB_shader_texture_lod); from 1.30 the texture section puts no stage limit on them.
# Derivative and interpolateAt* functions: "Fragment processing functions are only
# available in fragment shaders".  textureQueryLod: "available only in a fragment
# shader".  Geometry shader functions: "only available in geometry shaders".
# barrier: "only available in tessellation control and compute shaders" (4.60/3.20
# wording; compute arrives in 4.30 / ES 3.10).  memoryBarrierShared and
# groupMemoryBarrier: "Only available in compute shaders".  ftransform: "For vertex
# shaders only".
# Legacy texture functions (texture1D..., shadow2DProjLod): deprecated in 1.30, listed
# as deprecated in 1.30-4.10, "only in the compatibility profile" from 4.20.
# ftransform: deprecated 1.30, removed 1.40 (kept under ARB_compatibility / the
# compatibility profile).  noise1..noise4: deprecated in 4.40 (not removed).
# Vulkan-only subpassLoad (4.60/3.20 "Subpass-Input Functions") is omitted.
# Derivative functions, textureQueryLod and the bias variants also have a compute-only row
# brought by GL_NV_compute_shader_derivatives / GL_KHR_compute_shader_derivatives.
"""

GENERIC = """\
# Generic type families.  A row's generic names are expanded together:
#  * genType/genFType, genIType, genUType, genBType, genDType: one size for the whole
#    prototype; every generic of the prototype takes the same component count
#    (genType x with genIType y -> vec3 with ivec3); a scalar type written
#    plainly (float, int) stays scalar.
#  * vec, ivec, uvec, bvec, dvec (vector relational functions): vectors of 2..4, same
#    size across the prototype.
#  * mat / dmat: any float / double matrix, the same type in every position
#    (matrixCompMult).
#  * g prefix (gvec4, gsampler*, gimage*): the prefix expands to "", "i" or "u" for the
#    whole prototype at once: gvec4 texture(gsampler2D, vec2) means
#    vec4 texture(sampler2D, vec2), ivec4 texture(isampler2D, vec2),
#    uvec4 texture(usampler2D, vec2).  gvec4 pairs with gsampler/gimage by the
#    same prefix (the g_prefix table).  Non-g types (vec2 P, ivec2 offset, float
#    data) do not change.  Shadow samplers are never written with g in a
#    correct prototype (see ERRATA in the generator).
[generic]
genType = ["float", "vec2", "vec3", "vec4"]
genFType = ["float", "vec2", "vec3", "vec4"]
genIType = ["int", "ivec2", "ivec3", "ivec4"]
genUType = ["uint", "uvec2", "uvec3", "uvec4"]
genBType = ["bool", "bvec2", "bvec3", "bvec4"]
genDType = ["double", "dvec2", "dvec3", "dvec4"]
vec = ["vec2", "vec3", "vec4"]
ivec = ["ivec2", "ivec3", "ivec4"]
uvec = ["uvec2", "uvec3", "uvec4"]
bvec = ["bvec2", "bvec3", "bvec4"]
dvec = ["dvec2", "dvec3", "dvec4"]
mat = ["mat2", "mat3", "mat4", "mat2x2", "mat2x3", "mat2x4", "mat3x2", "mat3x3", "mat3x4", "mat4x2", "mat4x3", "mat4x4"]
dmat = ["dmat2", "dmat3", "dmat4", "dmat2x2", "dmat2x3", "dmat2x4", "dmat3x2", "dmat3x3", "dmat3x4", "dmat4x2", "dmat4x3", "dmat4x4"]
gvec4 = ["vec4", "ivec4", "uvec4"]
g_prefix = ["", "i", "u"]
# gsamplerX = ["samplerX", "isamplerX", "usamplerX"], gimageX = ["imageX", "iimageX", "uimageX"]
"""


def write_toml(rows, path):
    out = [HEADER, GENERIC]
    for r in rows:
        out.append("[[function]]")
        for f in FIELD_ORDER:
            if f not in r or r[f] is None:
                continue
            v = r[f]
            if isinstance(v, list):
                out.append("%s = %s" % (f, toml_list(v)))
            elif isinstance(v, int):
                out.append("%s = %d" % (f, v))
            else:
                out.append("%s = %s" % (f, toml_str(v)))
        out.append("")
    return emit(path, "\n".join(out))


def emit(path, text):
    """Write `text` to `path`; under --check, only say whether it differs."""
    if CHECK:
        with open(path, encoding="utf-8", newline="") as fh:
            current = fh.read()
        if current != text:
            print("stale: %s (rerun rules/builtins/gen_functions.py)" % path, file=sys.stderr)
            return False
        return True
    with open(path, "w", encoding="utf-8", newline="\n") as fh:
        fh.write(text)
    return True


def write_spec_prototypes(path):
    lines = set()
    for v in (120, 330, 400):
        found, _, _ = scan(False, v)
        for (name, ret, params) in found:
            lines.add("%d %s %d" % (v, name, len(params)))
    ordered = sorted(lines, key=lambda l: (int(l.split()[0]), l.split()[1], int(l.split()[2])))
    return emit(path, "\n".join(ordered) + "\n")


CHECK = False


def main(argv):
    global SPECS, CHECK
    if "--specs" in argv:
        SPECS = argv[argv.index("--specs") + 1]
    CHECK = "--check" in argv
    rows, notes = build_rows()
    current = write_toml(rows, os.path.join(HERE, "functions.toml"))
    current = write_spec_prototypes(os.path.join(HERE, "spec_prototypes.txt")) and current
    if CHECK:
        sys.exit(0 if current else 1)
    for n in notes:
        print("note:", n, file=sys.stderr)
    print("%d rows" % len(rows), file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
