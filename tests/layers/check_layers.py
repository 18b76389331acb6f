#!/usr/bin/env python3
"""The layering of imulab as a build fact.

Each library folder declares itself in its CMakeLists.txt with
    imulab_module(NAME DEPENDS a b c ...)        (a library: core/<folder>, ui)
    imulab_program(NAME FOLDER dir DEPENDS ...)  (an executable under app/)
This script reads those declarations, refuses a cycle among them, and then checks every
#include "..." in core/, ui/ and app/: a file may include its own module and the modules its
module DEPENDS on, nothing else. `core` in DEPENDS stands for every module under core/.
CMake alone cannot do this: it links static libraries in a cycle without a word.

Usage: check_layers.py SOURCE_DIR      exit 0 and the layer table, or 1 and every offending line.
"""
import os
import re
import sys

DECL = re.compile(r'^\s*imulab_(module|program)\(\s*([\w-]+)([^)]*)\)', re.M | re.S)


def words(text, key):
    """The words after KEY in a declaration, up to the next upper-case keyword."""
    m = re.search(r'\b' + key + r'\b((?:\s+(?![A-Z]+\b)[\w./${}-]+)*)', text)
    return m.group(1).split() if m else []


def declarations(root):
    mods = {}
    for top in ('core', 'ui', 'app'):
        for d, _, files in os.walk(os.path.join(root, top)):
            if 'CMakeLists.txt' not in files:
                continue
            text = open(os.path.join(d, 'CMakeLists.txt'), encoding='utf-8').read()
            text = re.sub(r'#.*', '', text)
            for kind, name, body in DECL.findall(text):
                folder = os.path.relpath(d, root)
                if kind == 'program':
                    folder = os.path.join(folder, words(body, 'FOLDER')[0])
                mods[name] = {'folder': folder.replace(os.sep, '/'), 'deps': words(body, 'DEPENDS'),
                              'library': kind == 'module', 'exclude': set(words(body, 'EXCLUDE'))}
    return mods


def expand(mods):
    core = sorted(n for n, m in mods.items() if m['folder'].startswith('core/') and m['library'])
    for m in mods.values():
        deps = []
        for d in m['deps']:
            deps += core if d == 'core' else [d]
        m['deps'] = deps
    return core


def order(mods):
    """Topological order; a cycle is a failure that names it."""
    done, path, out = set(), [], []

    def visit(n):
        if n in done:
            return
        if n in path:
            sys.exit('check_layers: the declared dependencies form a cycle: ' + ' -> '.join(path[path.index(n):] + [n]))
        if n not in mods:
            sys.exit('check_layers: %s depends on an undeclared module %s' % (path[-1], n))
        path.append(n)
        for d in mods[n]['deps']:
            visit(d)
        path.pop()
        done.add(n)
        out.append(n)

    for n in sorted(mods):
        visit(n)
    return out


def owner(mods, path):
    """The module of the deepest folder holding `path`. Two programs may build one folder, each
    EXCLUDEing the files of the other: a file then belongs to each program that builds it, and its
    includes must be declared by all of them (the first is named)."""
    return next(iter(owners(mods, path)), None)


def owners(mods, path):
    best, found = -1, []
    for n, m in sorted(mods.items()):
        f = m['folder'] + '/'
        if not path.startswith(f) or os.path.basename(path) in m.get('exclude', ()):
            continue
        if len(f) > best:
            best, found = len(f), [n]
        elif len(f) == best:
            found.append(n)
    return found


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else '.')
    mods = declarations(root)
    if not mods:
        sys.exit('check_layers: no imulab_module() declarations under ' + root)
    expand(mods)
    layers = order(mods)
    include_roots = ['core', 'ui', 'app']
    problems, edges = [], {}
    for top in include_roots:
        for d, _, files in os.walk(os.path.join(root, top)):
            for f in files:
                if not f.endswith(('.h', '.cpp')):
                    continue
                rel = os.path.relpath(os.path.join(d, f), root).replace(os.sep, '/')
                mine = owners(mods, rel)
                if not mine:
                    problems.append('%s: belongs to no declared module' % rel)
                    continue
                for me, (lineno, line) in [(me, l) for me in mine for l in enumerate(open(os.path.join(d, f), encoding='utf-8'), 1)]:
                    m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                    if not m:
                        continue
                    inc = m.group(1)
                    candidates = [os.path.normpath(os.path.join(os.path.dirname(rel), inc))]
                    candidates += [top_ + '/' + inc for top_ in include_roots]
                    target = next((c for c in candidates if os.path.isfile(os.path.join(root, c))), None)
                    if target is None:
                        continue  # generated (version.h) or outside the tree
                    other = owner(mods, target.replace(os.sep, '/'))
                    if other is None or me in owners(mods, target.replace(os.sep, '/')):
                        continue
                    edges[(me, other)] = edges.get((me, other), 0) + 1
                    if other not in mods[me]['deps']:
                        problems.append('%s:%d: includes "%s" of module %s, which %s does not depend on (DEPENDS %s)'
                                        % (rel, lineno, inc, other, me, ' '.join(mods[me]['deps']) or '-'))
    print('Layers, lowest first (module: folder; includes it makes of each module it depends on):')
    for n in layers:
        used = ['%s %d' % (d, edges[(n, d)]) for d in layers if (n, d) in edges]
        print('  %-12s %-24s %s' % (n, mods[n]['folder'], ', '.join(used) or '-'))
    if problems:
        print('\n%d include(s) against the layering:' % len(problems))
        for p in problems:
            print('  ' + p)
        return 1
    print('\nNo upward or circular include: %d includes across %d modules.' % (sum(edges.values()), len(mods)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
