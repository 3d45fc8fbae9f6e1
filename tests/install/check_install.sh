#!/usr/bin/env bash
# The installed program, as a user gets it (issue #13): `cmake --install` puts
# in shader-playground with its data, man page, .desktop file and icon; the
# installed copy finds its shipped presets by name from any folder and holds
# no path of the build machine; `cpack -G DEB` makes a package that unpacks
# and runs the same. With SP_TEST_DPKG_INSTALL=1, as root, the package is also
# installed with dpkg, run from /usr/bin, and removed again (CI does this).
#   tests/install/check_install.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "check_install: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" --strip > "$work/install.log"
bin=$prefix/bin/shader-playground
[ -x "$bin" ] || fail "no $bin"
[ ! -e "$prefix/bin/playground" ] || fail "a bare 'playground' was installed"
for f in share/shader-playground/presets/default.toml share/shader-playground/shaders/phong.frag \
         share/applications/shader-playground.desktop share/icons/hicolor/256x256/apps/shader-playground.png; do
  [ -f "$prefix/$f" ] || fail "missing $f"
done
if command -v help2man > /dev/null; then
  man=$prefix/share/man/man1/shader-playground.1.gz
  [ -f "$man" ] || fail "no compressed man page"
  zcat "$man" | grep -q 'compare\\-dir' || fail "the man page lacks --compare"
  zcat "$man" | grep -q '/usr/share/doc/shader' || fail "the man page does not say where the docs are"
fi
for f in copyright changelog.gz README.md docs/testing.md docs/presets.md; do
  [ -f "$prefix/share/doc/shader-playground/$f" ] || fail "missing share/doc/shader-playground/$f"
done
if command -v desktop-file-validate > /dev/null; then
  desktop-file-validate "$prefix/share/applications/shader-playground.desktop"
fi
# No path of the build machine in the program.
if strings "$bin" | grep -F -e "$source" -e "$build" > "$work/paths.txt"; then
  head -3 "$work/paths.txt" >&2
  fail "the installed program names build-tree paths"
fi
# A shipped preset by name, from another folder, with the build tree out of reach.
run_from_elsewhere() {
  local program=$1 out=$2
  (cd / && env -u SHADER_PLAYGROUND_ROOT -u DISPLAY "$program" --headless --preset default.toml --out "$out" \
     --width 64 --height 36 > /dev/null) || fail "$program could not render default.toml from /"
  [ -s "$out" ] || fail "$program wrote no $out"
}
run_from_elsewhere "$bin" "$work/installed.png"
"$bin" --version | grep -q '^shader-playground ' || fail "--version"
# Messages name the program as it was started.
"$bin" --headless --preset no_such_preset.toml --out "$work/x.png" 2>&1 | grep -q '^shader-playground: ' ||
  [ "$("$bin" --bogus-option 2>&1 | head -c 19)" = "shader-playground: " ] || fail "messages do not start with shader-playground:"
# The same with the build tree moved away: the installed copy must not need it.
mv "$build/shader-playground-source" "$work/marker"
trap 'mv "$work/marker" "$build/shader-playground-source"; rm -rf "$work"' EXIT
run_from_elsewhere "$bin" "$work/installed2.png"
mv "$work/marker" "$build/shader-playground-source"
trap 'rm -rf "$work"' EXIT

# The Debian package.
if command -v dpkg-deb > /dev/null && command -v cpack > /dev/null; then
  (cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" > "$work/cpack.log") || { cat "$work/cpack.log"; fail "cpack"; }
  deb=$(ls "$work"/shader-playground_*.deb)
  dpkg-deb -f "$deb" Depends | grep -q libglfw3 || fail "the package does not depend on libglfw3"
  # Debian's own checks of a package: no error and no warning.
  if command -v lintian > /dev/null; then
    lintian --fail-on error,warning --tag-display-limit 0 "$deb" > "$work/lintian.log" 2>&1 ||
      { grep -v 'root privileges' "$work/lintian.log" >&2; fail "lintian"; }
    echo "check_install: lintian: $(grep -c -e '^E:' -e '^W:' "$work/lintian.log" || true) errors and warnings"
  fi
  dpkg-deb -x "$deb" "$work/root"
  run_from_elsewhere "$work/root/usr/bin/shader-playground" "$work/deb.png"
  if [ "${SP_TEST_DPKG_INSTALL:-0}" = 1 ] && [ "$(id -u)" = 0 ] && ! dpkg -s shader-playground > /dev/null 2>&1; then
    dpkg -i "$deb" > "$work/dpkg.log" || { cat "$work/dpkg.log"; fail "dpkg -i"; }
    run_from_elsewhere /usr/bin/shader-playground "$work/dpkg.png"
    man -w shader-playground > /dev/null 2>&1 || [ ! -x "$(command -v man)" ] || fail "man shader-playground"
    dpkg -r shader-playground > /dev/null
    echo "check_install: dpkg -i, ran /usr/bin/shader-playground, dpkg -r"
  fi
  echo "check_install: $(basename "$deb"), $(du -k "$deb" | cut -f1) KiB"
fi
echo "check_install: ok"
