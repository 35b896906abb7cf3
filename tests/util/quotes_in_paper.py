# SPDX-License-Identifier: GPL-3.0-or-later
"""Every quotation of the paper in a fiv study report, checked against the paper's text: each quoted
piece (split at ' ... ', the report's elisions) must occur in the paper, after whitespace, dashes and
the paper's subscript and TeX spellings (E_1, $k_n \\approx 4 \\times 10^6$) are normalised.
Usage: python3 quotes_in_paper.py REPORT PAPER_TEXT; prints each missing piece; exit 1 when any."""
import re
import sys


def norm(t):
    t = t.replace('\u2014', '-').replace('\u2013', '-').replace('\ufb01', 'fi')
    t = re.sub(r'\$k_n \\approx 4 \\times 10\^6 \\text\{ N m\}\^\{-1\}\$', 'kn ~ 4e6', t)
    t = re.sub(r'E_(\d)', r'E\1', t).replace(' ,', ',').replace(' .', '.')
    # figure captions and blank lines the text extraction puts inside a paragraph
    t = re.sub(r'\n\s*\n(Fig\. \d+\..*\n\s*\n)*', ' ', t)
    return re.sub(r'\s+', ' ', t).strip().lower()


paper = norm(open(sys.argv[2], encoding='utf-8').read())
quotes = set()
for line in open(sys.argv[1], encoding='utf-8'):
    for m in re.finditer(r'(?:: |; |, )"([^"]{6,}?)"', line):
        quotes.add(m.group(1))
missing = [p for q in quotes for p in q.split(' ... ') if norm(p.replace('\\|', '|')) not in paper]
for p in missing:
    print('not in the paper:', p)
print(f'{len(quotes)} quotations, {len(missing)} pieces not in the paper')
sys.exit(1 if missing or not quotes else 0)
