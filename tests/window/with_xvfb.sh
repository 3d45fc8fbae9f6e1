#!/usr/bin/env bash
# Runs a command under a private Xvfb that this script starts and stops:
#   with_xvfb.sh COMMAND [ARGS...]     (XVFB_SCREEN=1920x1080x24 for another screen than 1280x800x24)
# The window tests need a real X server; CI has no display, so they bring one.
set -u
command -v Xvfb >/dev/null || { echo "with_xvfb.sh: Xvfb is missing (scripts/setup.sh installs xvfb)" >&2; exit 1; }
display=""
for n in $(seq 90 140); do
  if [ ! -e "/tmp/.X11-unix/X$n" ] && [ ! -e "/tmp/.X$n-lock" ]; then display=$n; break; fi
done
[ -n "$display" ] || { echo "with_xvfb.sh: no free display number" >&2; exit 1; }
Xvfb ":$display" -screen 0 "${XVFB_SCREEN:-1280x800x24}" -nolisten tcp -noreset >/dev/null 2>&1 &
xvfb_pid=$!
trap 'kill $xvfb_pid 2>/dev/null; wait $xvfb_pid 2>/dev/null' EXIT
for _ in $(seq 100); do
  [ -e "/tmp/.X11-unix/X$display" ] && break
  sleep 0.05
done
[ -e "/tmp/.X11-unix/X$display" ] || { echo "with_xvfb.sh: Xvfb did not start" >&2; exit 1; }
export DISPLAY=":$display"
# Dear ImGui's layout file goes to a fresh config folder: panels at their default places.
export XDG_CONFIG_HOME
XDG_CONFIG_HOME=$(mktemp -d)
"$@"
status=$?
rm -rf "$XDG_CONFIG_HOME"
exit $status
