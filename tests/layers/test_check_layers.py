#!/usr/bin/env python3
"""check_layers.py on small trees made here: it accepts a clean one and fails, naming the line, on
an upward include, an include of an undeclared neighbour, and a declared cycle."""
import os
import subprocess
import sys
import tempfile

CHECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'check_layers.py')


def tree(files):
    root = tempfile.mkdtemp(prefix='check_layers-')
    for path, text in files.items():
        full = os.path.join(root, path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, 'w', encoding='utf-8') as f:
            f.write(text)
    return root


def run(files):
    p = subprocess.run([sys.executable, CHECK, tree(files)], capture_output=True, text=True)
    return p.returncode, p.stdout + p.stderr


BASE = {
    'core/low/CMakeLists.txt': 'imulab_module(low)\n',
    'core/low/A.h': '#pragma once\n',
    'core/high/CMakeLists.txt': 'imulab_module(high DEPENDS low)\n',
    'core/high/B.h': '#include "low/A.h"\n',
    'core/side/CMakeLists.txt': 'imulab_module(side DEPENDS low)\n',
    'core/side/C.h': '#include "low/A.h"\n',
}

failures = []


def expect(name, files, code, needle):
    got, out = run(files)
    if got != code or needle not in out:
        failures.append('%s: exit %d (wanted %d), output lacks %r:\n%s' % (name, got, code, needle, out))


expect('clean tree', BASE, 0, 'No upward or circular include')
expect('upward include', dict(BASE, **{'core/low/A.cpp': '#include "high/B.h"\n'}), 1,
       'core/low/A.cpp:1: includes "high/B.h" of module high')
expect('undeclared neighbour', dict(BASE, **{'core/side/D.cpp': '\n#include "high/B.h"\n'}), 1,
       'core/side/D.cpp:2:')
expect('declared cycle', dict(BASE, **{'core/low/CMakeLists.txt': 'imulab_module(low DEPENDS high)\n'}), 1, 'cycle')
expect('file of no module', dict(BASE, **{'core/stray/E.h': '#pragma once\n'}), 1, 'belongs to no declared module')

for f in failures:
    print('FAIL ' + f)
print('%d of 5 cases passed' % (5 - len(failures)))
sys.exit(1 if failures else 0)
