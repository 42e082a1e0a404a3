#!/usr/bin/env bash
# npm test: every test the project has, on a fresh machine. The three static checks (types, lint,
# format) run side by side, and Debian's Chromium is found or installed (scripts/ensure-chromium.sh,
# mostly waiting on the network) while they and the unit tests run; the browser tests start once
# both are done (in two runs, see there). Each background job's output is shown when it is waited
# for, so nothing interleaves.
set -uo pipefail
cd "$(dirname "$0")/.."
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

bash scripts/ensure-chromium.sh > "$logs/chromium" 2>&1 &
chromium=$!

npx tsc --noEmit > "$logs/tsc" 2>&1 &
tsc=$!
npx eslint . > "$logs/eslint" 2>&1 &
eslint=$!
npx prettier --check . > "$logs/prettier" 2>&1 &
prettier=$!

failed=0
for check in tsc eslint prettier; do
  pid=${!check}
  if wait "$pid"; then
    echo "$check: passed"
  else
    echo "$check: FAILED"
    cat "$logs/$check"
    failed=1
  fi
done
if [ "$failed" = 1 ]; then
  kill "$chromium" 2> /dev/null
  exit 1
fi

npx vitest run --project unit
unit=$?

if ! wait "$chromium"; then
  echo "ensure-chromium: FAILED"
  cat "$logs/chromium"
  exit 1
fi
cat "$logs/chromium"
if [ "$unit" != 0 ]; then exit "$unit"; fi

# The browser tests in two runs. First, one file at a time, those that measure time or memory on the
# page (time to first press, frames drawn while idle, the 1x clock, the guide's stepped speed,
# playback rate, JS heap): another browser beside them would be what they measure. Then the rest
# two files at a time: a browser test keeps about one core busy (load ~1.3 on two cores while they
# ran one by one), so two at once took 107 s for four files that took 140 s one by one.
timed=(tests/e2e/firstMinutes.e2e.test.ts tests/e2e/online.e2e.test.ts tests/e2e/guide.e2e.test.ts
  tests/e2e/memory.e2e.test.ts tests/e2e/offline.e2e.test.ts)
npx vitest run --project e2e "${timed[@]}" || exit 1
exclude=()
for f in "${timed[@]}"; do exclude+=(--exclude "$f"); done
npx vitest run --project e2e --fileParallelism --maxWorkers 2 "${exclude[@]}"
