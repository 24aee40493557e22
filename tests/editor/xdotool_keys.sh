#!/usr/bin/env bash
# Drives the real editor window with XTEST key events (xdotool), inside an X
# display (run it under xvfb-run). Every step waits for what the editor logs
# (with a generous limit), never for a fixed time; the one sleep is the
# duration a key is held, which is an input.
#
#   xdotool_keys.sh DONUT_BINARY DIR SCENARIO
#     DIR/start.json    the net to open (written by the test)
#     DIR/log.txt       the editor's log
#     DIR/frames.json   its --frame-stats, written when it exits
#     edit:  Tab, held Up, ctrl+s (-> DIR/first.json), ctrl+z, ctrl+s (-> DIR/second.json)
#     keys:  three fast ] taps, five fast Tabs, Up held for 1 s
#     panel: ctrl+click on the panel's N slider (a text field then), ] 4 0 Enter, Tab, held Up
#     select X1 Y1 X2 Y2 X3 Y3 BX0 BY0 BX1 BY1: shift-click three points (window pixels), a Ctrl
#            box drag from (BX0, BY0) to (BX1, BY1), R held (rotate), O (proportional on), three
#            Ctrl+Shift wheel steps (its radius), ctrl+z, ctrl+s
#     chords: ctrl+a, alt+a, ctrl+a, ctrl+KP_Add, shift+space (each as xdotool taps it: the
#            modifier let go before the key), R then S held with Ctrl pressed during each,
#            ctrl+i, then a (adaptive mode on) and F12
#     file:  the panel's Save field: a path in a missing folder typed and Enter (refused), Tab,
#            held Up, ctrl+s (-> DIR/saved.json), alt+a, DIR/other.json typed and Enter, ctrl+s
#     analysis: V five times (Phong -> normals -> patch id -> zebra -> isophotes -> Gaussian
#            curvature), each waiting for the HUD's line in the log, F12, then Shift+V (back to isophotes)
#     present CAPTURE: a right-button orbit, F12 (-> DIR/donut-screenshot-001.png), then what the
#            X server shows of the window (CAPTURE, the donut_x_capture tool -> DIR/window.ppm);
#            the window resized to 1200 x 900, F12 twice (-> 002, 003), the window again
#            (-> DIR/resized.ppm)
set -euo pipefail

binary=$1 dir=$2 scenario=$3
shift 3
points=("$@")
log="$dir/log.txt"
limit_s=60   # per step: far above what a loaded 2-core machine needs

# In DIR: screenshots (F12) are written to the working directory.
(cd "$dir" && exec "$binary" --net "$dir/start.json" --tess 33 --size 1024x768 --save "$dir/saved.json" \
  --autosave "$dir/autosave.json" --frame-stats "$dir/frames.json") > "$log" 2>&1 &
editor=$!
# SIGTERM ends the editor cleanly (it finishes its frame and saves to --save,
# exit 0): let it, before xvfb-run takes the display away. Its exit status is
# the script's when the steps passed, so a session that ends in an error (a
# GL error under DONUT_GL_DEBUG, a failed save) fails the test.
stop_editor() {
  local status=$? editor_status=0
  kill "$editor" 2>/dev/null || true
  for _ in $(seq 1 200); do kill -0 "$editor" 2>/dev/null || break; sleep 0.05; done
  kill -9 "$editor" 2>/dev/null || true
  wait "$editor" || editor_status=$?
  if [ "$status" -eq 0 ] && [ "$editor_status" -ne 0 ]; then
    echo "xdotool_keys: the editor exited with status $editor_status (its log: $log)" >&2
    exit "$editor_status"
  fi
  exit "$status"
}
trap stop_editor EXIT

# wait_for TEXT [COUNT]: until the log has COUNT (default 1) lines with TEXT.
wait_for() {
  local text=$1 count=${2:-1} deadline=$((SECONDS + limit_s))
  while [ "$(grep -cF -- "$text" "$log" || true)" -lt "$count" ]; do
    if ! kill -0 "$editor" 2>/dev/null; then echo "xdotool_keys: the editor exited while waiting for '$text'" >&2; exit 1; fi
    if [ $SECONDS -ge $deadline ]; then echo "xdotool_keys: no '$text' (x$count) in the log after ${limit_s} s" >&2; exit 1; fi
    sleep 0.05
  done
}

# hold_up N [SECONDS]: Up down until the editor says it moves a point (its
# Nth move), a hold (default 0.3 s), Up up, until it says the move is
# finished. The test reads which point moved from the log.
hold_up() {
  local n=$1 hold=${2:-0.3}
  xdotool keydown Up
  wait_for "moving point" "$n"
  sleep "$hold"  # the hold duration (an input; 0.6 units at 2 units/s in 0.3 s)
  xdotool keyup Up
  wait_for "moved point" "$n"
}

wait_for "window ready for input"
window=$(xdotool search --sync --name "donut editor" | head -n 1)
# No window manager: XTEST keys go to the window with the input focus.
xdotool windowfocus --sync "$window"
xdotool mousemove --sync 1000 740  # a corner of the scene, away from the panel and the donut

case $scenario in
  edit)
    xdotool key Tab
    hold_up 1
    xdotool key ctrl+s
    wait_for "saved $dir/saved.json" 1
    cp "$dir/saved.json" "$dir/first.json"
    xdotool key ctrl+z
    wait_for "undid nudge point 0"
    xdotool key ctrl+s
    wait_for "saved $dir/saved.json" 2
    cp "$dir/saved.json" "$dir/second.json"
    ;;
  keys)
    xdotool key bracketright bracketright bracketright
    wait_for "tessellation level N = 36"
    xdotool key Tab Tab Tab Tab Tab
    hold_up 1 1.0  # long enough for a slow (sanitised) build to draw it
    ;;
  panel)
    # The N slider is the panel's first widget (the panel is docked at 0, 0;
    # no autosave offer above it with a fresh autosave path).
    xdotool mousemove --window "$window" --sync 110 56
    xdotool keydown ctrl click 1 keyup ctrl
    wait_for "keyboard: panel"
    xdotool key bracketright 4 0 Return  # ] is no digit: the field drops it, and the editor never sees it
    wait_for "tessellation level N = 40"
    wait_for "keyboard: editor"
    xdotool mousemove --sync 1000 740
    xdotool key Tab
    hold_up 1
    ;;
  select)
    for k in 0 2 4; do
      xdotool mousemove --window "$window" --sync "${points[$k]}" "${points[$((k + 1))]}"
      xdotool keydown shift click 1 keyup shift
      wait_for "$((k / 2 + 1)) selected"
    done
    xdotool mousemove --window "$window" --sync "${points[6]}" "${points[7]}"
    xdotool keydown ctrl mousedown 1
    xdotool mousemove --window "$window" --sync "${points[8]}" "${points[9]}"
    xdotool mouseup 1 keyup ctrl
    wait_for "box select"
    xdotool keydown r
    wait_for "rotate "
    sleep 0.3  # the hold duration (an input: 27 degrees at 90 a second)
    xdotool keyup r
    wait_for "rotated"
    xdotool key o
    wait_for "proportional editing on"
    xdotool keydown ctrl keydown shift click 4 click 4 click 4 keyup shift keyup ctrl
    wait_for "radius 2.66"
    xdotool key ctrl+z
    wait_for "undid rotate"
    xdotool key ctrl+s
    wait_for "saved $dir/saved.json"
    ;;
  chords)
    # xdotool's key lets go of a chord's modifier before its key, as a quick
    # hand often does: each chord fires its action alone, never its key's.
    xdotool key ctrl+a
    wait_for "select all: 16 selected"
    xdotool key alt+a
    wait_for "select none: 0 selected"
    xdotool key ctrl+a
    wait_for "select all: 16 selected" 2
    xdotool key ctrl+KP_Add
    wait_for "select more"
    xdotool key shift+space  # nothing under the pointer: the set stays (a Space alone would empty it)
    wait_for "16 selected" 4
    # Ctrl pressed during a held R, then a held S (as a Blender hand snaps):
    # the transforms go on, no Ctrl+R (reset) or Ctrl+S (save).
    for transform in r s; do
      xdotool keydown "$transform"
      wait_for "16 points (release the keys to finish)" "$([ $transform = r ] && echo 1 || echo 2)"
      xdotool keydown ctrl
      sleep 0.2  # the hold duration (an input)
      xdotool keyup ctrl keyup "$transform"
    done
    wait_for "scaled 16 points"
    xdotool key ctrl+i
    wait_for "select invert"
    xdotool key a
    xdotool key F12
    wait_for "wrote donut-screenshot-001.png"
    ;;
  file)
    # The Save field is the panel's first text field (no point selected, so
    # the control point section is one row short).
    type_into_save_field() {
      xdotool mousemove --window "$window" --sync 120 702 click 1
      wait_for "keyboard: panel" "$1"
      xdotool key ctrl+a
      xdotool type --delay 5 "$2"
      xdotool key Return
      wait_for "keyboard: editor" "$1"
    }
    type_into_save_field 1 "$dir/missing/net.json"
    wait_for "the net is still here, unsaved"
    xdotool mousemove --sync 1000 740
    xdotool key Tab
    hold_up 1
    xdotool key ctrl+s
    wait_for "saved $dir/saved.json"
    xdotool key alt+a  # none selected: the panel's rows where they were
    wait_for "select none"
    type_into_save_field 2 "$dir/other.json"
    wait_for "saved $dir/other.json"
    xdotool mousemove --sync 1000 740
    xdotool key ctrl+s
    wait_for "saved $dir/other.json" 2
    ;;
  present)
    # The orbit's frames present their view alone (the panel on screen is
    # unchanged). F12's frame is drawn whole, read back, presented, and then
    # logged: once the log says so, the window shows that frame (or a later
    # one of the same view).
    xdotool mousemove --window "$window" --sync 600 400 mousedown 3
    for step in $(seq 1 12); do xdotool mousemove --window "$window" --sync $((600 + 10 * step)) 400; done
    xdotool mouseup 3
    xdotool key F12
    wait_for "wrote donut-screenshot-001.png"
    "${points[0]}" "$window" "$dir/window.ppm"
    # Resized: the second F12's frame is at least the second after it (the
    # first may be drawn at the old size).
    xdotool windowsize --sync "$window" 1200 900
    xdotool key F12
    wait_for "wrote donut-screenshot-002.png"
    xdotool key F12
    wait_for "wrote donut-screenshot-003.png"
    "${points[0]}" "$window" "$dir/resized.ppm"
    ;;
  analysis)
    for line in "shading: normals" "shading: patch id" "zebra 16 stripes" "isophotes 12 bands" "HUD: K  "; do
      xdotool key v
      wait_for "$line"
    done
    xdotool key F12
    wait_for "wrote donut-screenshot-001.png"
    xdotool key shift+v
    wait_for "isophotes 12 bands" 2
    ;;
  *) echo "xdotool_keys: unknown scenario '$scenario'" >&2; exit 2 ;;
esac
