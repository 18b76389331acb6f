#!/usr/bin/env python3
"""The man page and the bash completion of imulab-cli, from its own help, so they cannot drift.

Usage: make_docs.py IMULAB_CLI VERSION OUTDIR   writes OUTDIR/imulab-cli.1 and OUTDIR/imulab-cli (completion)
"""
import gzip
import os
import re
import subprocess
import sys
import tempfile


def run_help(cli, *args):
    home = tempfile.mkdtemp(prefix='imulab-doc-home-')
    env = dict(os.environ, HOME=home, LC_ALL='C.UTF-8')
    env.pop('XDG_DATA_HOME', None)
    env.pop('XDG_CONFIG_HOME', None)
    out = subprocess.run([cli, 'help', *args], capture_output=True, text=True, env=env, check=True).stdout
    return out.replace(home, '~')


def commands(overview):
    found, inside = [], False
    for line in overview.splitlines():
        if line.startswith('Commands:'):
            inside = True
            continue
        if inside:
            m = re.match(r'^  (\S+)\s+(.*)$', line)
            if not m:
                break
            if m.group(1) != 'help':
                found.append((m.group(1), m.group(2)))
    return found


def options(text):
    return sorted(set(re.findall(r'^\s+(?:-\w, )?(--[\w-]+)', text, re.M)))


def roff(text):
    out = []
    for line in text.splitlines():
        line = line.replace('\\', '\\\\').replace('-', '\\-')
        if line.startswith(('.', "'")):
            line = '\\&' + line
        out.append(line)
    return '\n'.join(out)


def write_man(outdir, name, text):
    """The page, and its gzip as Debian installs it (no name or time stamp in it: reproducible)."""
    with open(os.path.join(outdir, name), 'w', encoding='utf-8') as f:
        f.write(text)
    with open(os.path.join(outdir, name + '.gz'), 'wb') as raw:
        with gzip.GzipFile(filename='', mode='wb', fileobj=raw, compresslevel=9, mtime=0) as f:
            f.write(text.encode('utf-8'))


def main():
    cli, version, outdir = sys.argv[1:4]
    overview = run_help(cli)
    cmds = commands(overview)
    page = ['.TH IMULAB\\-CLI 1 "" "imulab %s" "User Commands"' % version,
            '.SH NAME', 'imulab\\-cli \\- batch analyses for the MEMS IMU reliability procedure',
            '.SH SYNOPSIS', '.B imulab\\-cli', '.I command', '[options]',
            '.SH DESCRIPTION', '.nf', roff(overview), '.fi', '.SH COMMANDS']
    completion = {}
    for name, summary in cmds:
        text = run_help(cli, name)
        page += ['.SS %s' % roff(name), roff(summary), '.PP', '.nf', roff(text), '.fi']
        completion[name] = options(text)
    page += ['.SH EXIT STATUS', '0 success, 1 the work failed, 2 wrong command line.',
             '.SH SEE ALSO', '.BR imulab (1)', '']
    write_man(outdir, 'imulab-cli.1', '\n'.join(page))
    write_man(outdir, 'imulab.1', '\n'.join([
        '.TH IMULAB 1 "" "imulab %s" "User Commands"' % version,
        '.SH NAME', 'imulab \\- the bench application of IMU Reliability Lab',
        '.SH SYNOPSIS', '.B imulab', '[\\-\\-db FILE] [FILE.imulab...]',
        '.SH DESCRIPTION',
        'Runs the reliability procedure of MEMS inertial measurement units at a test bench (De Pasquale & Soma 2010):',
        'the six\\-position test, the static recording and its Allan deviation, the vibration schedule, the signal tests,',
        'the comparison before and after, the verdict and the PDF report. Its README is in',
        '/usr/share/doc/imulab; the same analyses in batch: imulab\\-cli(1).',
        '.SH OPTIONS', '.TP', '.B \\-\\-db FILE', 'Open the lab database FILE (default: the one used last).',
        '.TP', '.B \\-\\-version', 'Print the version.',
        '.SH SEE ALSO', '.BR imulab\\-cli (1)', '']))
    lines = ['# bash completion for imulab-cli, generated from its help (imulab %s)' % version,
             '_imulab_cli()', '{',
             '    local cur="${COMP_WORDS[COMP_CWORD]}" command="${COMP_WORDS[1]}"',
             '    if [ "$COMP_CWORD" -eq 1 ]; then',
             '        COMPREPLY=($(compgen -W "%s help --version" -- "$cur"))' % ' '.join(n for n, _ in cmds),
             '        return', '    fi',
             '    case "$command" in']
    for name, opts in completion.items():
        lines.append('        %s) COMPREPLY=($(compgen -W "%s" -- "$cur")) ;;' % (name, ' '.join(opts)))
    lines += ['        help) COMPREPLY=($(compgen -W "%s" -- "$cur")) ;;' % ' '.join(n for n, _ in cmds),
              '    esac',
              '    # Files where an option takes one, and for the commands that read or write them.',
              '    [ ${#COMPREPLY[@]} -eq 0 ] && COMPREPLY=($(compgen -f -- "$cur"))',
              '}', 'complete -o filenames -F _imulab_cli imulab-cli', '']
    with open(os.path.join(outdir, 'imulab-cli'), 'w', encoding='utf-8') as f:
        f.write('\n'.join(lines))


if __name__ == '__main__':
    main()
