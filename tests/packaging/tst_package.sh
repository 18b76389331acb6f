#!/usr/bin/env bash
# The Debian package as a lab PC gets it: built with CPack from this build tree, unpacked with
# dpkg-deb -x into a temporary root, its imulab-cli asked for its version and help, its imulab started
# on the offscreen platform (its translations found), and the desktop file, the AppStream metainfo
# and the package checked by desktop-file-validate, appstreamcli and lintian (errors fail; warnings
# are printed).
# Usage: tst_package.sh BUILD_DIR VERSION
set -euo pipefail
build="$1" version="$2"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cpack --config "$build/CPackConfig.cmake" -B "$work/out" >"$work/cpack.log" 2>&1 || { cat "$work/cpack.log"; fail "cpack"; }
deb="$(find "$work/out" -maxdepth 1 -name "imulab_*_amd64.deb" | head -1)"
[ -n "$deb" ] || fail "no imulab_<version>_amd64.deb in $(ls "$work/out")"
case "$(basename "$deb")" in "imulab_${version}_amd64.deb") ;; *) fail "package named $(basename "$deb"), not imulab_${version}_amd64.deb" ;; esac
dpkg-deb -f "$deb" Depends | grep -q 'libqt6sql6-sqlite' || fail "Depends lacks the Qt SQLite driver: $(dpkg-deb -f "$deb" Depends)"
dpkg-deb -f "$deb" Depends | grep -q 'libqt6core6' || fail "Depends lacks the shared libraries dpkg-shlibdeps finds"
dpkg-deb -f "$deb" Depends | grep -q 'libqcustomplot' || fail "Depends lacks QCustomPlot's library"

root="$work/root"
dpkg-deb -x "$deb" "$root"
for f in usr/bin/imulab usr/bin/imulab-cli usr/libexec/imulab/imulab-report usr/share/applications/org.imulab.ImuLab.desktop \
         usr/share/metainfo/org.imulab.ImuLab.metainfo.xml usr/share/icons/hicolor/scalable/apps/org.imulab.ImuLab.svg \
         usr/share/icons/hicolor/48x48/apps/org.imulab.ImuLab.png usr/share/icons/hicolor/256x256/apps/org.imulab.ImuLab.png \
         usr/share/man/man1/imulab-cli.1.gz usr/share/man/man1/imulab.1.gz usr/share/bash-completion/completions/imulab-cli \
         usr/share/doc/imulab/copyright usr/share/doc/imulab/README.md; do
  [ -e "$root/$f" ] || fail "the package has no /$f"
done

# The unpacked binaries, with the system's Qt (no LD_LIBRARY_PATH: nothing of the build tree is used).
got="$("$root/usr/bin/imulab-cli" --version)"
[ "$got" = "imulab-cli $version" ] || fail "imulab-cli --version said '$got', not 'imulab-cli $version'"
"$root/usr/bin/imulab-cli" help | grep -q '^  report ' || fail "imulab-cli help lists no report command"
zcat "$root/usr/share/man/man1/imulab-cli.1.gz" | grep -q '^\.SS report' || fail "the man page has no report command"
grep -q ' report) COMPREPLY' "$root/usr/share/bash-completion/completions/imulab-cli" || fail "the completion knows no report"
# `report` is handed to the installed imulab-report (../libexec/imulab from imulab-cli).
cli_db="$work/cli.sqlite"
HOME="$work/home" "$root/usr/bin/imulab-cli" campaign new --unit PKG-1 --template quick --db "$cli_db" >/dev/null 2>&1 || fail "campaign new"
HOME="$work/home" "$root/usr/bin/imulab-cli" report --session 1 -o "$work/r.pdf" --db "$cli_db" 2>"$work/report.log" || { cat "$work/report.log"; fail "imulab-cli report"; }
head -c 5 "$work/r.pdf" | grep -q '%PDF-' || fail "imulab-cli report wrote no PDF"
gui="$(QT_QPA_PLATFORM=offscreen "$root/usr/bin/imulab" --version)"
[ "$gui" = "imulab $version" ] || fail "imulab --version said '$gui', not 'imulab $version'"
log="$work/gui.log"
HOME="$work/home" XDG_RUNTIME_DIR="$work" QT_QPA_PLATFORM=offscreen QT_LOGGING_RULES="imulab.ui.i18n.debug=true" LANG=en_GB.UTF-8 \
  "$root/usr/bin/imulab" --db "$work/lab.sqlite" --quit-after 1500 >"$log" 2>&1 || { cat "$log"; fail "imulab did not start and close"; }
grep -q 'installed "en"' "$log" || { cat "$log"; fail "imulab found no translation"; }

desktop-file-validate "$root/usr/share/applications/org.imulab.ImuLab.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net --explain "$root/usr/share/metainfo/org.imulab.ImuLab.metainfo.xml" || fail "appstreamcli validate"
lintian_out="$work/lintian.txt"
lintian --no-tag-display-limit "$deb" >"$lintian_out" 2>&1 || true
cat "$lintian_out"
if grep -q '^E: ' "$lintian_out"; then fail "lintian reports errors"; fi
echo "PASS: $(basename "$deb"): $(grep -c '^W: ' "$lintian_out" || true) lintian warning(s)"
