#!/usr/bin/python3
"""Writes the call table of traces/FORMAT.md from traces/calls.def.

The table sits between the markers <!-- calls:begin --> and <!-- calls:end -->;
everything else in FORMAT.md is hand-written. With --check the script changes
nothing and exits 1 when the table is stale (a ctest runs it that way), so the
documentation cannot drift from calls.def.

Usage: scripts/gen_format_calls.py [--check]
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
CALLS_DEF = ROOT / "traces" / "calls.def"
FORMAT_MD = ROOT / "traces" / "FORMAT.md"
BEGIN, END = "<!-- calls:begin -->", "<!-- calls:end -->"

TYPES = {
    "p": "prim", "k": "blend", "e": "enum", "b": "bits", "z": "bool",
    "c": "byte", "C": "ubyte", "s": "short", "S": "ushort", "i": "int",
    "u": "uint", "f": "float", "d": "double", "r": "ref",
    "F": "float[n]", "I": "int[n]", "M": "float[16]", "N": "double[16]",
}
BYTES = {"z": 1, "c": 1, "C": 1, "s": 2, "S": 2, "d": 8, "r": 8, "M": 64, "N": 128,
         "F": 1, "I": 1}  # a list: its u8 count, then 4 bytes a value

# Parameter names as in the GL reference pages, by exact name or by the
# family a name starts with (longest prefix wins).
PARAMS = {
    "window": "width height",
    "glBegin": "mode",
    "glVertex": "x y z w", "glNormal3": "nx ny nz", "glColor": "red green blue alpha",
    "glTexCoord": "s t r q", "glRect": "x1 y1 x2 y2",
    "glMatrixMode": "mode", "glLoadMatrix": "m", "glMultMatrix": "m",
    "glLoadTransposeMatrix": "m", "glMultTransposeMatrix": "m",
    "glTranslate": "x y z", "glRotate": "angle x y z", "glScale": "x y z",
    "glFrustum": "left right bottom top near far", "glOrtho": "left right bottom top near far",
    "glViewport": "x y width height", "glScissor": "x y width height", "glDepthRange": "near far",
    "glLight": "light pname param", "glLightfv": "light pname params", "glLightiv": "light pname params",
    "glLightModel": "pname param", "glLightModelfv": "pname params", "glLightModeliv": "pname params",
    "glMaterial": "face pname param", "glMaterialfv": "face pname params",
    "glMaterialiv": "face pname params",
    "glColorMaterial": "face mode", "glShadeModel": "mode",
    "glEnable": "cap", "glDisable": "cap", "glDepthFunc": "func", "glDepthMask": "flag",
    "glClearDepth": "depth", "glCullFace": "mode", "glFrontFace": "mode",
    "glPolygonMode": "face mode", "glPolygonOffset": "factor units",
    "glBlendFunc": "sfactor dfactor", "glBlendEquation": "mode",
    "glBlendColor": "red green blue alpha", "glAlphaFunc": "func ref",
    "glColorMask": "red green blue alpha", "glClear": "mask",
    "glClearColor": "red green blue alpha", "glPointSize": "size", "glLineWidth": "width",
    "glHint": "target mode", "glPushAttrib": "mask",
    "glNewList": "list mode", "glCallList": "list", "glCallLists": "n type lists",
    "glGenLists": "range", "glDeleteLists": "list range", "glListBase": "base",
    "glEnableClientState": "array", "glDisableClientState": "array",
    "glVertexPointer": "size type stride pointer", "glNormalPointer": "type stride pointer",
    "glColorPointer": "size type stride pointer", "glTexCoordPointer": "size type stride pointer",
    "glInterleavedArrays": "format stride pointer", "glDrawArrays": "mode first count",
    "glDrawElements": "mode count type indices",
    "glDrawRangeElements": "mode start end count type indices", "glArrayElement": "i",
    "glBindTexture": "target texture",
    "glTexImage2D": "target level internalformat width height border format type pixels",
    "glTexParameter": "target pname param", "glTexEnv": "target pname param",
    "glTexEnvfv": "target pname params", "glFog": "pname param", "glFogfv": "pname params",
}


def param_names(name, count):
    best = max((k for k in PARAMS if name.startswith(k)), key=len, default=None)
    names = PARAMS[best].split() if best else []
    if len(names) < count:
        names += [f"arg{k + 1}" for k in range(len(names), count)]
    return names[:count]


def read_calls():
    """(section title, [(name, signature)]) in calls.def order. A comment line
    right before a run of calls titles that run."""
    sections, previous_comment = [], None
    for line in CALLS_DEF.read_text().splitlines():
        call = re.match(r'^GFX_CALL\((\w+),\s*"(\w*)"\)', line)
        if call:
            if previous_comment is not None or not sections:
                title = (previous_comment or "Calls").split(":")[0].strip()
                sections.append((title, []))
            sections[-1][1].append((call.group(1), call.group(2)))
            previous_comment = None
        else:
            comment = re.match(r"^//\s*(.*)$", line)
            previous_comment = comment.group(1) if comment else None
    return sections


def binary_size(name, sig):
    if name == "data":
        return "13 + the block's bytes"
    if name == "unmodelled":
        return "2 + the name's length"
    fixed = sum(BYTES.get(c, 4) for c in sig)
    return f"{fixed} + 4n" if any(c in "FI" for c in sig) else str(fixed)


def text_args(name, sig):
    if name == "data":
        return "`ID TYPE COUNT`, then COUNT values"
    if name == "unmodelled":
        return "`NAME`"
    if not sig:
        return "(none)"
    names = param_names(name, len(sig))
    return " ".join(f"`{n}`:{TYPES[c]}" for n, c in zip(names, sig))


def table():
    out = []
    index = 0
    for title, calls in read_calls():
        out.append(f"\n### {title}\n")
        out.append("| id | call | arguments (text order) | binary bytes after the id |")
        out.append("|---:|---|---|---|")
        for name, sig in calls:
            out.append(f"| {index} | `{name}` | {text_args(name, sig)} | {binary_size(name, sig)} |")
            index += 1
    out.append(f"\n{index} calls in all.\n")
    return "\n".join(out)


def main():
    check = "--check" in sys.argv[1:]
    text = FORMAT_MD.read_text()
    start, end = text.find(BEGIN), text.find(END)
    if start < 0 or end < start:
        sys.exit(f"{FORMAT_MD}: the markers {BEGIN} and {END} are missing")
    updated = text[: start + len(BEGIN)] + "\n" + table() + "\n" + text[end:]
    if updated == text:
        return 0
    if check:
        print(f"{FORMAT_MD}: the call table is stale; run scripts/gen_format_calls.py", file=sys.stderr)
        return 1
    FORMAT_MD.write_text(updated)
    print(f"updated {FORMAT_MD}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
