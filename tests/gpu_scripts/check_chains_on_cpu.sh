#!/usr/bin/env bash
# The device's chain scripts (scripts/gpu-run-chains, scripts/gpu-run-chain) run here on the CPU:
# two point-robot chains, detached, each proven, certified and (where certified) verified, and a
# third that certifies a carried proof (the room's chord proof, repacked without its points and
# gzipped, as a CPU's proof is carried to the device); `wait` brings their logs back. CI cannot reach the device; this keeps the scripts working
# between device sessions.
#   check_chains_on_cpu.sh SOURCE_DIR OMPL_INFEAS_EXE WORK_DIR
set -euo pipefail
src=$1 exe=$2 work=$3
rm -rf "$work"
mkdir -p "$work/bundle"
ln -s "$src/scripts" "$work/scripts"
ln -s "$src/scenes" "$work/scenes"
# A bundle whose `run` calls this build's binary, as gpu-bundle's calls the bundled ones.
printf '#!/usr/bin/env bash\nshift\nexec %q "$@"\n' "$exe" > "$work/bundle/run"
chmod +x "$work/bundle/run"
"$exe" repack "$src/tests/data/point2d_enclosed_goal_chord.proof" "$work/chord.proof" > /dev/null
gzip "$work/chord.proof"
printf 'one point2d_enclosed_goal 1 -- --levels 2\ntwo point2d_enclosed_goal 2 -- --levels 2 --patches 4\n' > "$work/chains.txt"
printf 'three point2d_enclosed_goal chord.proof.gz -- --levels 2\n' >> "$work/chains.txt"
cd "$work"
OUT=$work/out BUNDLE=$work/bundle BACKEND=cpu CHECK=0 THREADS=1 PROVE_TIME=60 WAIT=170 \
  scripts/gpu-run-chains chains.txt > chains.log 2>&1 || { cat chains.log; exit 1; }
cat chains.log
grep -q 'still running: none' chains.log || { echo "FAIL: a chain was still running"; exit 1; }
# Growth is timed, so whether a chain's proof certifies can differ from run to run; what must
# hold is that each chain went through its steps and that a certified proof was verified.
log() { tar xzOf out/chains.tgz "./$1.$2.log" 2>/dev/null; }
for name in one two; do
  log "$name" prove | grep -q '^prove: exit 10' || { echo "FAIL: chain $name was not proven"; exit 1; }
  log "$name" certify | grep -q '^certify .*: exit' || { echo "FAIL: chain $name did not certify"; exit 1; }
  if [ -f ".gpu-kept/$name.certified.proof" ]; then
    log "$name" verify | grep -q 'verdict: VALID (level certified)' ||
      { echo "FAIL: chain $name's certified proof was not verified at level certified"; exit 1; }
  else
    log "$name" certify | grep -q '^not certified' || { echo "FAIL: chain $name kept no proof"; exit 1; }
    ! log "$name" verify | grep -q . || { echo "FAIL: chain $name verified a proof it did not certify"; exit 1; }
  fi
done
# The carried chord proof is certified at its first shifted level, whatever the timing.
log three prove | grep -q '^prove: carried chord.proof.gz' || { echo "FAIL: chain three did not take the carried proof"; exit 1; }
log three certify | grep -q '^certify .*: exit 0' || { echo "FAIL: the carried proof was not certified"; exit 1; }
log three verify | grep -q 'verdict: VALID (level certified)' || { echo "FAIL: the carried proof's certified one was not verified"; exit 1; }
echo "the chains went through prove (or took the carried proof), certify and (where certified) verify"
