#!/usr/bin/env bash
# Checks that an HTML report of report/html_report.hpp renders in Debian's headless Chromium:
#   1. --dump-dom after load: body must carry data-images-ok="true" (the report's inline
#      script sets it when every <img> decoded and every <svg> has a non-empty box);
#   2. --screenshot at 1200 x 2000: the PNG must exist and be larger than a blank page.
# Usage: report_browser_test.sh REPORT.html [SCREENSHOT.png]
# (default screenshot: REPORT.png beside the report). Fails, never skips, without chromium.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 REPORT.html [SCREENSHOT.png]" >&2
  exit 2
fi
report=$(realpath -- "$1")
screenshot=${2:-${report%.html}.png}
chromium=${CHROMIUM:-/usr/bin/chromium}
min_screenshot_bytes=8000

if [[ ! -x "$chromium" ]]; then
  echo "FAIL: $chromium not found: install Debian's chromium package (apt-get install chromium;" \
       "it is listed in .ci/debian-test-packages)" >&2
  exit 1
fi
if [[ ! -s "$report" ]]; then
  echo "FAIL: $report does not exist or is empty" >&2
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf -- "$work"' EXIT
# Chromium writes its profile and caches under HOME / XDG directories: keep them in $work.
export HOME="$work/home" XDG_CONFIG_HOME="$work/config" XDG_CACHE_HOME="$work/cache"
mkdir -p "$HOME"

# Chromium's own messages, without the harmless complaints about the missing D-Bus.
show_log() { grep -v -e 'dbus' -e 'unexpected operator' "$1" | tail -n 20 >&2 || true; }

run_chromium() {
  local profile
  profile=$(mktemp -d -p "$work" profile.XXXXXX)
  timeout 120 "$chromium" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --disable-dev-shm-usage --user-data-dir="$profile" --virtual-time-budget=5000 "$@"
}

url="file://$report"
if ! run_chromium --dump-dom "$url" >"$work/dom.html" 2>"$work/dom.log"; then
  echo "FAIL: chromium --dump-dom failed; its messages:" >&2
  show_log "$work/dom.log"
  exit 1
fi
if ! grep -q 'data-images-ok="true"' "$work/dom.html"; then
  state=$(grep -o 'data-images-ok="[a-z]*"' "$work/dom.html" | head -n 1 || true)
  echo "FAIL: the report did not render completely in chromium (${state:-no data-images-ok attribute})" >&2
  show_log "$work/dom.log"
  exit 1
fi
echo "ok: data-images-ok=\"true\" after load ($(grep -o '<img' "$work/dom.html" | wc -l) images," \
     "$(grep -o '<svg' "$work/dom.html" | wc -l) svg elements)"

rm -f -- "$screenshot"
if ! run_chromium --hide-scrollbars --window-size=1200,2000 --screenshot="$screenshot" "$url" \
    >"$work/shot.log" 2>&1; then
  echo "FAIL: chromium --screenshot failed; its messages:" >&2
  show_log "$work/shot.log"
  exit 1
fi
if [[ ! -f "$screenshot" ]]; then
  echo "FAIL: chromium wrote no screenshot $screenshot" >&2
  show_log "$work/shot.log"
  exit 1
fi
bytes=$(stat -c %s -- "$screenshot")
if (( bytes < min_screenshot_bytes )); then
  echo "FAIL: the screenshot $screenshot has only $bytes bytes (a blank page?)" >&2
  exit 1
fi
echo "ok: screenshot $screenshot ($bytes bytes)"
