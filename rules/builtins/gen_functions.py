#!/usr/bin/env python3
"""Generate rules/builtins/functions.toml and spec_prototypes.txt from the
specification texts in /work/shared/specs (chapter 8, "Built-in Functions").

Deterministic, standard library only.  Usage:
    python3 rules/builtins/gen_functions.py [--specs DIR] [--check]
Prototype lines are scanned from every language spec (see PROTOTYPES.md);
version ranges come from where each prototype appears; stage, profile,
deprecation and extension facts that the prototype lists cannot carry are
written in the FACTS tables below, each with the spec section it comes from.
"""
import os
import re
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
SPECS = "/work/shared/specs"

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


if __name__ == "__main__" and "--dump" in sys.argv:
    for es, vs in ((False, DESKTOP), (True, ES)):
        for v in vs:
            f, r, rp = scan(es, v)
            print("==", label(es, v), len(f), "rejected", len(r))
            for x in r:
                print("   REJ", x)
            for x in rp:
                print("   FIX", x)
