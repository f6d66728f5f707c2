#!/usr/bin/env bash
# Installs what the browser end-to-end test needs: Debian's chromium and
# playwright-core (npm ci, from the committed package-lock.json).
# Idempotent and quick when everything is there.  In CI (CI=true) a failed
# installation is an error; elsewhere it only means the browser test is
# skipped (test/test_web.pl says so).
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cd "$here"

as_root() {
    if [ "$(id -u)" -eq 0 ]; then "$@"
    elif command -v sudo >/dev/null 2>&1; then sudo -n "$@"
    else return 1
    fi
}

fail() {
    echo "test/e2e/setup.sh: $*" >&2
    if [ "${CI:-}" = true ]; then exit 1; fi
    echo "test/e2e/setup.sh: the browser test will be skipped" >&2
    exit 0
}

if [ ! -x /usr/bin/chromium ]; then
    echo "test/e2e/setup.sh: installing chromium with apt-get" >&2
    log=$(mktemp)
    if as_root apt-get update -qq >"$log" 2>&1 &&
       DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq chromium >>"$log" 2>&1; then
        rm -f "$log"
    else
        tail -n 20 "$log" >&2
        rm -f "$log"
        fail "could not install chromium (apt-get failed)"
    fi
fi

if ! command -v npm >/dev/null 2>&1; then
    fail "npm is not installed"
fi

# npm ci only when node_modules is missing or older than the lock file.
stamp=node_modules/.package-lock.json
if [ ! -f "$stamp" ] || [ package-lock.json -nt "$stamp" ] ||
   [ ! -d node_modules/playwright-core ]; then
    echo "test/e2e/setup.sh: npm ci (playwright-core)" >&2
    npm ci --no-audit --no-fund --loglevel=error >&2 ||
        fail "npm ci failed"
fi
exit 0
