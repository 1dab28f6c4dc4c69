"""Unit tests of check_book.py's overflow check (the DOM marks come from
screenshot-book.sh's probe; Chromium escapes '>' in attribute values)."""

import os
import sys
import unittest

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import check_book  # noqa: E402

PAGE = ('<html lang="en" data-overflow-measured="2"><body>'
        '<span class="katex-display"%s><span class="katex"><annotation encoding="application/x-tex">'
        'A_{Scanlan,\\dot\\Delta,Ls}</annotation></span></span></body></html>')


class Overflow(unittest.TestCase):
    def test_a_wide_display_fails_and_names_its_tex(self):
        problems = check_book.check_overflow(PAGE % ' data-overflow="912&gt;750"', "p.html")
        self.assertEqual(len(problems), 1)
        self.assertIn("912px wide in a 750px box", problems[0])
        self.assertIn("A_{Scanlan", problems[0])

    def test_a_fitting_page_passes(self):
        self.assertEqual(check_book.check_overflow(PAGE % "", "p.html"), [])

    def test_a_page_the_probe_did_not_measure_fails(self):
        raw = (PAGE % "").replace(' data-overflow-measured="2"', "")
        self.assertEqual(len(check_book.check_overflow(raw, "p.html")), 1)


if __name__ == "__main__":
    unittest.main()
