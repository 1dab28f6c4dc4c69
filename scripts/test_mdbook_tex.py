#!/usr/bin/env python3
"""Unit tests of the TeX-protecting preprocessor (python3 -m unittest discover -s scripts).

The end-to-end test is the book itself: scripts/build-book.sh checks that
every formula of every page (derivations/AUTHORING.md has the tricky ones)
reaches the HTML unchanged."""

import json
import os
import subprocess
import sys
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import mdbook_tex as m  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def unescape_md(s):
    """What CommonMark does to backslash escapes of ASCII punctuation."""
    out, i = [], 0
    while i < len(s):
        if s[i] == "\\" and i + 1 < len(s) and s[i + 1] in m.PUNCT:
            out.append(s[i + 1])
            i += 2
        else:
            out.append(s[i])
            i += 1
    return "".join(out)


class Escaping(unittest.TestCase):
    def test_round_trip_through_markdown_escapes(self):
        for tex in [r"T_{GwLs} = R_Z(\beta+\pi/2)\,R_Y(-\theta)",
                    r"\tilde\beta \approx \beta + \frac{v}{U\cos\theta}",
                    r"\begin{bmatrix} a & b \\ c & d \end{bmatrix}",
                    r"\{x\}\;\|y\|\!*'`<>#"]:
            esc = m.escape_tex(tex)
            self.assertEqual(unescape_md(esc), tex)
            self.assertNotIn("_", esc.replace("\\_", ""))
            self.assertNotIn("*", esc.replace("\\*", ""))

    def test_trailing_blanks_stripped_inside_formula(self):
        self.assertEqual(m.escape_tex("a  \nb"), "a\nb")


class Finding(unittest.TestCase):
    def find(self, text):
        return [(l, t, r) for l, t, r, _ in m.find_math(text)]

    def test_inline_dollars_follow_pandoc_rule(self):
        self.assertEqual(self.find("a $x_1$ b"), [("$", "x_1", "$")])
        self.assertEqual(self.find("costs $5 and $10"), [])
        self.assertEqual(self.find("$ x$ and $x $"), [])
        self.assertEqual(self.find("$x$1"), [])

    def test_display_and_backslash_delimiters(self):
        self.assertEqual(self.find("$$\na\n$$\n"), [("$$", "\na\n", "$$")])
        self.assertEqual(self.find(r"\(a\) and \[b\]"), [("\\(", "a", "\\)"), ("\\[", "b", "\\]")])

    def test_code_is_left_alone(self):
        self.assertEqual(self.find("`$x_1$` and $`y_1`$"), [])
        self.assertEqual(self.find("```\n$x_1$\n```\n"), [])
        self.assertEqual(self.find("~~~rust\nlet a = \"$x$\";\n~~~\n"), [])
        self.assertEqual(self.find("> ```\n> $x_1$\n>\n> $y$\n> ```\n"), [])

    def test_math_fence(self):
        self.assertEqual(m.find_math("```math\na \\\\ b\n```\n", with_kind=True),
                         [("fence", "$$", "a \\\\ b", "$$", 1)])
        quoted = "> ```math\n> a_1 \\\\\n> b\n> ```\n"
        self.assertEqual(m.find_math(quoted), [("$$", "a_1 \\\\\nb", "$$", 1)])
        self.assertEqual(m.protect(quoted), "> $$\n> a\\_1 \\\\\\\\\n> b\n> $$\n")
        self.assertEqual(m.protect("```math\na_1\n\n```\n"), "$$\na\\_1\n$$\n")

    def test_blockquote_continuation(self):
        text = "> $$ a \\\\\n> b_1 $$\n"
        self.assertEqual(self.find(text), [("$$", " a \\\\\nb_1 ", "$$")])
        self.assertEqual(m.protect(text), "> $$ a \\\\\\\\\n> b\\_1 $$\n")

    def test_html_blocks_are_raw(self):
        self.assertEqual(m.protect("<div>\n$x_1$\n</div>\n"), "<div>\n$x_1$\n</div>\n")
        # An inline tag at the start of a paragraph is not an HTML block.
        self.assertEqual(m.protect("<span>x</span> $x_1$\n"), "<span>x</span> $x\\_1$\n")

    def test_errors(self):
        with self.assertRaises(m.TexError):
            m.protect("$$\na\n")
        with self.assertRaises(m.TexError):
            m.protect("$$\na\n\nb\n$$\n")
        with self.assertRaises(m.TexError):
            m.protect(r"\(a")


class Protecting(unittest.TestCase):
    def test_literal_dollars_are_fenced_off(self):
        self.assertEqual(m.protect("costs $5"), 'costs <span class="nomath">$</span>5')
        self.assertEqual(m.protect("a \\$ b"), 'a <span class="nomath">$</span> b')

    def test_backslash_delimiters_survive(self):
        self.assertEqual(unescape_md(m.protect(r"\(x_1\)")), r"\(x_1\)")

    def test_preprocessor_protocol(self):
        script = os.path.join(HERE, "mdbook_tex.py")
        self.assertEqual(subprocess.run([sys.executable, script, "supports", "html"]).returncode, 0)
        chapter = {"name": "c", "content": "$a_i*b$", "number": None, "sub_items": [],
                   "path": "c.md", "source_path": "c.md", "parent_names": []}
        book = {"items": [{"Chapter": chapter}, "Separator"]}
        out = subprocess.run([sys.executable, script], input=json.dumps([{}, book]),
                             capture_output=True, text=True, check=True).stdout
        self.assertEqual(json.loads(out)["items"][0]["Chapter"]["content"], "$a\\_i\\*b$")
        chapter["content"] = "$$ unclosed"
        bad = subprocess.run([sys.executable, script], input=json.dumps([{}, book]),
                             capture_output=True, text=True)
        self.assertNotEqual(bad.returncode, 0)
        self.assertIn("unclosed $$", bad.stderr)


if __name__ == "__main__":
    unittest.main()
