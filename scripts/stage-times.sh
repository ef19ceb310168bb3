# Sourced by the set-up and CI scripts (demo.sh, test.sh, sanitize-and-fuzz.sh): `stage_done LABEL` prints
# "== stage LABEL: N s (M s in all)", the time since the previous call and since the first script of the run
# started (VSNAV_STAGE_START, exported, so that a script started by another goes on counting). These are the
# lines scripts/fresh-machine-check.sh quotes, and where CI's time goes.
export VSNAV_STAGE_START=${VSNAV_STAGE_START:-$(date +%s)}
stage_clock=$(date +%s)
stage_done() {
  local now
  now=$(date +%s)
  echo "== stage $1: $((now - stage_clock)) s ($((now - VSNAV_STAGE_START)) s in all)"
  stage_clock=$now
}
