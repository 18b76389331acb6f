#!/usr/bin/env python3
"""Fills the English plural forms that lupdate leaves empty in imulab_en.ts.

English is the source language: its .ts holds only the strings with a count (%n, %Ln), written with
"(s)" after the counted word ("%n curve(s)"). This writes "%n curve" and "%n curves" for each
unfinished entry; entries already translated (by hand, e.g. "is" for "are") are left alone.
Run after `cmake --build build --target update_translations`:  translations/english_plurals.py
"""
import pathlib
import re
import sys

TS = pathlib.Path(__file__).with_name("imulab_en.ts")
ENTRY = re.compile(
    r'<source>(?P<src>[^<]*)</source>\s*<translation type="unfinished">\s*'
    r'<numerusform></numerusform>\s*<numerusform></numerusform>\s*</translation>', re.S)
COUNTED = re.compile(r'(%L?n )([\w ]+?)\(s\)')


def forms(source):
    match = COUNTED.search(source)
    if not match:
        return source, source  # nothing to inflect ("%Ln missing")
    head, word = match.group(1), match.group(2)
    one = source[:match.start()] + head + word + source[match.end():]
    many = source[:match.start()] + head + word + "s" + source[match.end():]
    return one, many


def fill(text):
    def replace(m):
        one, many = forms(m.group("src"))
        return ("<source>%s</source>\n        <translation>\n            <numerusform>%s</numerusform>\n"
                "            <numerusform>%s</numerusform>\n        </translation>" % (m.group("src"), one, many))
    return ENTRY.subn(replace, text)


if __name__ == "__main__":
    text, count = fill(TS.read_text(encoding="utf-8"))
    TS.write_text(text, encoding="utf-8")
    print("%s: %d plural entr%s filled" % (TS.name, count, "y" if count == 1 else "ies"))
    sys.exit(0)
