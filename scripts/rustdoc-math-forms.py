#!/usr/bin/env python3
"""Rewrite maths in Rust doc comments into the rustdoc-safe forms of derivations/AUTHORING.md.

Display maths `$$ ... $$` (one or several doc lines) become a ```math fenced block;
inline `$...$` becomes $`...`$. Code spans and fenced code blocks are left alone.
Usage: scripts/rustdoc-math-forms.py FILE.rs [...]   (edits in place, prints changed files)
"""
import re
import sys

DOC = re.compile(r"^(\s*)(///|//!)( ?)(.*)$")


def convert_inline(text):
    out, i = [], 0
    while i < len(text):
        if text[i] == "`":
            j = text.find("`", i + 1)
            if j < 0:
                out.append(text[i:])
                break
            out.append(text[i : j + 1])
            i = j + 1
        elif text.startswith("$`", i):
            # already converted: copy $`...`$ verbatim
            j = text.find("`$", i + 2)
            if j < 0:
                out.append(text[i:])
                break
            out.append(text[i : j + 2])
            i = j + 2
        elif text[i] == "$":
            j = text.find("$", i + 1)
            if j < 0 or j == i + 1:
                out.append(text[i:])
                break
            out.append("$`" + text[i + 1 : j] + "`$")
            i = j + 1
        else:
            out.append(text[i])
            i += 1
    return "".join(out)


def convert(lines):
    out, in_fence, display, changed = [], False, None, False
    for line in lines:
        m = DOC.match(line)
        if not m:
            out.append(line)
            continue
        ind, mark, sp, body = m.groups()
        pre = f"{ind}{mark} "
        if display is not None:
            if "$$" in body:
                head, tail = body.split("$$", 1)
                if head.strip():
                    display.append(head)
                out.append(pre + "```math")
                out.extend(pre + d.strip() if d.strip() else f"{ind}{mark}" for d in display)
                out.append(pre + "```")
                if tail.strip():
                    out.append(pre + convert_inline(tail.strip()))
                display, changed = None, True
            else:
                display.append(body)
            continue
        if body.lstrip().startswith("```"):
            in_fence = not in_fence
            out.append(line)
            continue
        if in_fence:
            out.append(line)
            continue
        if "$$" in body:
            head, rest = body.split("$$", 1)
            if "$$" in rest:
                formula, tail = rest.split("$$", 1)
                if head.strip():
                    out.append(pre + convert_inline(head.rstrip()))
                out.append(pre + "```math")
                out.append(pre + formula.strip())
                out.append(pre + "```")
                if tail.strip():
                    out.append(pre + convert_inline(tail.strip()))
                changed = True
            else:
                if head.strip():
                    out.append(pre + convert_inline(head.rstrip()))
                display = [rest] if rest.strip() else []
            continue
        new = convert_inline(body)
        if new != body:
            changed = True
        out.append(f"{ind}{mark}{sp}{new}")
    return out, changed


for path in sys.argv[1:]:
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    new, changed = convert(lines)
    if changed:
        with open(path, "w", encoding="utf-8") as f:
            f.write("\n".join(new))
        print(path)
