#!/usr/bin/env bash
# The last step of scripts/waves, on a waveform already written:
#
#   scripts/lib/waves_open.sh WAVEFORM SAVE_FILE [--no-open]
#
# opens WAVEFORM in GTKWave with the layout SAVE_FILE, or, when it cannot
# (--no-open, no display: neither $DISPLAY nor $WAYLAND_DISPLAY set, no
# gtkwave on PATH, or gtkwave fails to start), prints the waveform's path
# and the gtkwave command that opens it later, and nothing of gtkwave's.
# Exit: 0, 2 bad usage.
set -euo pipefail
die() { echo "waves: $*" >&2; exit 2; }
[ $# -ge 2 ] && [ $# -le 3 ] || die "expected WAVEFORM SAVE_FILE [--no-open], got $# argument(s)"
out=$1 save=$2 open=1
if [ $# -eq 3 ]; then
  [ "$3" = --no-open ] || die "expected --no-open, got '$3'"
  open=0
fi
[ -f "$out" ] || die "$out: no such waveform"
# The command, quoted so that it can be pasted into a shell as it is.
command=$(printf '%q %q %q' gtkwave "$out" "$save")
later() {
  echo "waves: $1; to open it later:"
  echo "  $command"
  exit 0
}
echo "waves: waveform written to $out"
[ "$open" -eq 1 ] || later "--no-open"
[ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] || later "no display (\$DISPLAY and \$WAYLAND_DISPLAY unset)"
command -v gtkwave >/dev/null || later "gtkwave is not installed (apt-get install gtkwave)"
# GTKWave's own chatter (and, should it fail, its usage text) stays out of
# the terminal.
rc=0
gtkwave "$out" "$save" >/dev/null 2>&1 || rc=$?
[ "$rc" -eq 0 ] || later "gtkwave could not start (exit $rc)"
