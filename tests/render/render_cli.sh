#!/usr/bin/env bash
# scansim render as a user runs it: frames from a hand-written saved run, the video failure
# without ffmpeg (exit 1, frames kept), and clear errors (naming the file, line or option) with no frames written for
# a missing run, a truncated timeseries.csv, a bad size, fps or camera, an unwritable output.
# Once scansim run draws frames (output.frames), the live frames of a short run must be the
# replayed frames byte for byte.
# usage: render_cli.sh SCANSIM WORKDIR [SOURCE_DIR]
set -u
scansim=$1
work=$2
src=${3:-}
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fails=0
check() { # check DESCRIPTION COMMAND...: the command must succeed
  if ! "${@:2}"; then echo "FAIL: $1"; fails=$((fails + 1)); fi
}

mkdir run
{
  echo "t,x,y,z,psi,theta,phi,alpha,epsilon,alpha_d,epsilon_d,mode_az,mode_el,pointing_error"
  awk 'BEGIN { for (i = 0; i <= 12; i++) { t = 0.04 * i;
    printf "%.17g,%.17g,0,-3000,0,0,0.1,%.17g,0.02,%.17g,0.02,0,0,nan\n", t, 250 * t, 0.3 * t, 0.3 * t } }'
} > run/timeseries.csv
printf 't,kind,detail\n0,phase,"SEARCH"\n' > run/events.csv

# frames: 13 samples over 0.48 s at 25 fps -> 13 frames, the requested size
out=$("$scansim" render run --camera split --size 320x180 --out frames_out 2>err.txt)
rc=$?
check "render exits 0 (got $rc: $(cat err.txt))" test $rc -eq 0
check "13 frames" test "$(ls frames_out/frames | grep -c '^frame_.*\.png$')" -eq 13
check "frame_000012.png exists" test -s frames_out/frames/frame_000012.png
check "PNG of 320x180" test "$(od -An -tx1 -j16 -N8 frames_out/frames/frame_000000.png | tr -d ' \n')" = "00000140000000b4"
check "summary line names the frames" grep -q "13 frames (split, 320x180, 25 fps)" <<<"$out"
check "no progress bar when stderr is not a terminal" test ! -s err.txt

# default output directory is the run directory
check "default --out is RUN_DIR" "$scansim" render run --size 64x36 --fps 5
check "5 fps over 0.48 s -> frames 0..2" test "$(ls run/frames | wc -l)" -eq 3

# --video without ffmpeg (PATH holds none): a clear message, the frames kept, exit 1 (the video
# asked for was not made)
mkdir -p nobin
PATH="$PWD/nobin" "$scansim" render run --size 64x36 --out vid --video >/dev/null 2>vid_err.txt
rc=$?
check "--video without ffmpeg exits 1 (got $rc)" test $rc -eq 1
check "--video names ffmpeg" grep -q "no video made: ffmpeg is not installed" vid_err.txt
check "--video keeps the frames" test -s vid/frames/frame_000000.png

# --video with an ffmpeg on PATH: a stand-in that records its arguments and writes the output
mkdir -p fakebin
cat > fakebin/ffmpeg <<'FAKE'
#!/bin/sh
echo "$@" > "$(dirname "$0")/args.txt"
for last; do :; done
[ -n "${FAKE_FFMPEG_FAIL:-}" ] && exit 1
echo video > "$last"
FAKE
chmod +x fakebin/ffmpeg
printf 'scene: "handmade"\n' > run/scene.resolved.yaml
out=$(PATH="$PWD/fakebin:$PATH" "$scansim" render run --size 64x36 --fps 10 --out vidok --video 2>vid_err.txt)
rc=$?
check "--video with ffmpeg exits 0 (got $rc: $(cat vid_err.txt))" test $rc -eq 0
check "--video writes DIR/<scene>.mp4" test -s vidok/handmade.mp4
check "--video tells where" grep -q "video: vidok/handmade.mp4" <<<"$out"
check "ffmpeg gets the rate and the frame pattern" grep -q -- "-framerate 10 -i vidok/frames/frame_%06d.png" fakebin/args.txt
FAKE_FFMPEG_FAIL=1 PATH="$PWD/fakebin:$PATH" "$scansim" render run --size 64x36 --out vidbad --video >/dev/null 2>vid_err.txt
rc=$?
check "a failing ffmpeg exits 1 (got $rc)" test $rc -eq 1
check "a failing ffmpeg is reported, the frames kept" grep -q "ffmpeg failed; the frames are in vidbad/frames/" vid_err.txt
check "frames kept when ffmpeg fails" test -s vidbad/frames/frame_000000.png
rm run/scene.resolved.yaml

# errors: exit code, message, nothing written
expect_error() { # expect_error CODE PATTERN OUTDIR ARGS...
  local code=$1 pattern=$2 outdir=$3
  shift 3
  "$scansim" render "$@" >/dev/null 2>e.txt
  local rc=$?
  check "render $* exits $code (got $rc)" test $rc -eq "$code"
  check "render $*: message '$pattern' (got: $(cat e.txt))" grep -q -- "$pattern" e.txt
  if [ -n "$outdir" ]; then check "render $*: nothing in $outdir" test ! -e "$outdir"; fi
}
expect_error 1 "nothing/timeseries.csv: No such file" out_missing nothing --out out_missing
head -c -7 run/timeseries.csv > cut.csv && mkdir -p cut && mv cut.csv cut/timeseries.csv
expect_error 1 "cut/timeseries.csv:14: the last line has no end" out_cut cut --out out_cut
expect_error 2 "size: '10x' is not WxH" out_size run --size 10x --out out_size
expect_error 2 "size 8x8: the width and height must be positive, from 16 to 8192 pixels each" out_size run --size 8x8 --out out_size
expect_error 2 "size 0x0: the width and height must be positive, from 16 to 8192" out_size run --size 0x0 --out out_size
expect_error 2 "size -5x40: the width and height must be positive" out_size run --size -5x40 --out out_size
expect_error 2 "fps: 0 is out of range" out_fps run --fps 0 --out out_fps
expect_error 2 "fps: 'abc' is not a number" out_fps run --fps abc --out out_fps
expect_error 2 "unknown camera 'top'" out_cam run --camera top --out out_cam
touch afile
expect_error 1 "afile: exists and is not a directory" "" run --out afile/sub
# an existing directory nobody may write into, root included (sysfs)
if [ -d /sys/kernel ] && ! mkdir /sys/kernel/frames 2>/dev/null; then
  expect_error 1 "/sys/kernel/frames: cannot create the directory" "" run --out /sys/kernel
fi
if [ "$(id -u)" -ne 0 ]; then # permissions bind only a user other than root
  mkdir ro && chmod 555 ro
  expect_error 1 "ro/frames: cannot create the directory: Permission denied" "" run --out ro
  chmod 755 ro
fi
expect_error 2 "usage: scansim render" "" 

# live frames (scansim run with output.frames) against the replay of the same run
if [ -n "$src" ] && [ -f "$src/scenes/maneuver-hold.yaml" ]; then
  "$scansim" run "$src/scenes/maneuver-hold.yaml" --set output.frames=true --set output.plots=false \
    --until 0.4 --out live >/dev/null 2>live_err.txt
  if [ -d live/frames ]; then
    check "the live run wrote 11 frames" test "$(ls live/frames | grep -c '^frame_.*\.png$')" -eq 11
    "$scansim" render live --out replayed >/dev/null 2>&1
    for f in live/frames/frame_*.png; do
      check "live $(basename "$f") equals its replay" cmp -s "$f" "replayed/frames/$(basename "$f")"
    done
  else
    echo "render_cli: scansim run does not draw frames yet (output.frames): live check skipped"
  fi
fi

if [ $fails -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "render_cli: all checks passed"
