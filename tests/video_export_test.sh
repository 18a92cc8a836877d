#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# dactyl render --video, checked from outside with Debian's ffprobe and
# ffmpeg: an MP4 is H.264 and a WebM VP9, of the asked size, with the frame
# count the command reports, lasting as long as the spelling within one
# frame at any --fps and --speed; a decoded frame matches the PNG renderer's
# frame for the same time (PSNR at least 35 dB); --strip draws the letter
# strip with the current letter highlighted; bad names, odd sizes and
# unwritable places get a message and leave no file.
#   video_export_test.sh DACTYL
set -euo pipefail
dactyl="$1"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
text="Hello world"

# probe FILE FIELD: one field of the first video stream (or format=duration).
probe() {
  ffprobe -v error -count_frames -select_streams v:0 -show_entries "$2" -of csv=p=0 "$1" |
    head -1 | tr -d ',[:space:]'
}

# frame FILE K OUT.png: decoded frame K of a video.
frame() { ffmpeg -v error -y -i "$1" -vf "select=eq(n\,$2)" -frames:v 1 "$3"; }

# psnr A.png B.png: the average PSNR in dB ("inf" when equal).
psnr() {
  ffmpeg -v info -i "$1" -i "$2" -lavfi psnr -f null - 2>&1 | sed -n 's/.*average:\([0-9.inf]*\).*/\1/p'
}

# check FILE CODEC WIDTH HEIGHT FPS SPEED
check() {
  local file="$1" codec="$2" width="$3" height="$4" fps="$5" speed="$6"
  "$dactyl" render international "$text" --video "$work/$file" --size "${width}x${height}" \
    --fps "$fps" --speed "$speed" >"$work/log" 2>&1 || fail "$file: $(cat "$work/log")"
  local line frames spelled
  line="$(grep "^wrote $work/$file" "$work/log")" || fail "$file: no 'wrote' line: $(cat "$work/log")"
  frames="$(sed -n 's/.*, \([0-9]*\) frames at.*/\1/p' <<<"$line")"
  spelled="$(sed -n 's/.* \([0-9.]*\) s spelled at speed.*/\1/p' <<<"$line")"
  [[ "$line" == *"speed ${speed}"* ]] || fail "$file: the speed is not said: $line"
  [[ "$(probe "$work/$file" stream=codec_name)" == "$codec" ]] ||
    fail "$file: codec $(probe "$work/$file" stream=codec_name), not $codec"
  [[ "$(probe "$work/$file" stream=width)" == "$width" &&
     "$(probe "$work/$file" stream=height)" == "$height" ]] || fail "$file: not ${width}x${height}"
  local counted duration
  counted="$(probe "$work/$file" stream=nb_read_frames)"
  [[ "$counted" == "$frames" ]] || fail "$file: $counted frames decoded, $frames reported"
  duration="$(probe "$work/$file" format=duration)"
  awk -v d="$duration" -v s="$spelled" -v fps="$fps" -v n="$frames" 'BEGIN {
        frame = 1 / fps
        if (d - s > frame + 0.002 || s - d > frame + 0.002) exit 1
        if (n / fps - d > frame / 2 || d - n / fps > frame / 2) exit 1
      }' || fail "$file: lasts $duration s for $spelled s of spelling, $frames frames at $fps fps"
  # Frame 12 against the PNG renderer's frame at 12 / fps.
  frame "$work/$file" 12 "$work/decoded.png"
  "$dactyl" render international "$text" --out "$work/reference.png" \
    --size "${width}x${height}" --speed "$speed" \
    --time "$(awk -v fps="$fps" 'BEGIN { printf "%.6f", 12 / fps }')" >/dev/null
  local db
  db="$(psnr "$work/decoded.png" "$work/reference.png")"
  awk -v db="$db" 'BEGIN { exit !(db == "inf" || db + 0 >= 35) }' ||
    fail "$file: frame 12 is $db dB from the PNG renderer's"
  echo "$file: $codec ${width}x${height}, $frames frames at $fps fps, $duration s" \
       "for $spelled s spelled; frame 12 at $db dB"
}

check hello.mp4 h264 320 240 30 1.50
check hello.webm vp9 256 256 25 0.80

# The strip: a light band across the top, the current letter's box in it.
"$dactyl" render international "$text" --video "$work/strip.mp4" --size 320x320 --strip \
  >/dev/null 2>&1 || fail "--strip failed"
frame "$work/strip.mp4" 10 "$work/strip.png"
ffmpeg -v error -y -i "$work/strip.png" -f rawvideo -pix_fmt rgb24 "$work/strip.rgb"
python3 - "$work/strip.rgb" 320 <<'EOF' || fail "--strip: no strip in the frame"
import sys
data = open(sys.argv[1], "rb").read()
w = int(sys.argv[2])
band = w // 10
def px(x, y):
    i = (y * w + x) * 3
    return data[i], data[i + 1], data[i + 2]
light = sum(1 for y in range(band) for x in range(w) if min(px(x, y)) > 225)
yellow = sum(1 for y in range(band) for x in range(w)
             if px(x, y)[0] > 220 and 150 < px(x, y)[1] < 230 and px(x, y)[2] < 120)
dark = sum(1 for y in range(band) for x in range(w) if max(px(x, y)) < 110)
print(f"strip: {light} light, {yellow} highlight, {dark} text pixels in the top {band} rows")
sys.exit(0 if light > w * band // 3 and yellow > 30 and dark > 20 else 1)
EOF

# expect STATUS WHAT ARGS...: fails with STATUS, says WHAT, leaves no file.
expect() {
  local status="$1" what="$2"
  shift 2
  set +e
  "$dactyl" render international "$text" "$@" >"$work/log" 2>&1
  local got=$?
  set -e
  [[ $got == "$status" ]] || fail "$*: status $got, not $status: $(cat "$work/log")"
  grep -q -- "$what" "$work/log" || fail "$*: no '$what' in: $(cat "$work/log")"
  echo "$*: $(head -1 "$work/log")"
}
expect 2 "must end in .mp4 or .webm" --video "$work/hello.avi"
expect 2 "must end in .mp4 or .webm" --video "$work/hello.MP4.txt"
expect 2 "the size must be even" --video "$work/odd.mp4" --size 321x240
expect 1 "$work/missing/a.mp4" --video "$work/missing/a.mp4"
touch "$work/plain"
expect 1 "$work/plain/a.webm" --video "$work/plain/a.webm"
[[ ! -e "$work/hello.avi" && ! -e "$work/odd.mp4" ]] || fail "a refused video was written"
ls "$work" | grep -q '\.tmp\.' && fail "a temporary file was left: $(ls "$work")"
echo "video export: all checks passed"
