#!/usr/bin/env bash
# Start a throwaway PostgreSQL for the records tests and print the export lines for it.
#
#   eval "$(bash scripts/start-postgres.sh)"      # sets TRUCKLOC_TEST_PG_URL, TRUCKLOC_TEST_PG_DATA
#   bash scripts/start-postgres.sh stop           # stops the cluster named by TRUCKLOC_TEST_PG_DATA
#
# Installs the Debian "postgresql" package when no server binaries are found, initialises a
# cluster in a fresh temp dir, starts it on a free loopback port (trust auth, loopback only),
# creates the database "truckloc_test". Everything goes to stderr except the export lines.
set -euo pipefail

log() { echo "start-postgres: $*" >&2; }

find_bindir() {
    local d found=""
    for d in /usr/lib/postgresql/*/bin; do
        if [[ -x "$d/initdb" && -x "$d/pg_ctl" && -x "$d/postgres" ]]; then
            found="$d"
        fi
    done
    if [[ -z "$found" ]] && command -v initdb >/dev/null 2>&1 && command -v pg_ctl >/dev/null 2>&1
    then
        found="$(dirname "$(readlink -f "$(command -v initdb)")")"
    fi
    echo "$found"
}

if [[ "${1:-}" == "stop" ]]; then
    data="${2:-${TRUCKLOC_TEST_PG_DATA:-}}"
    [[ -n "$data" && -d "$data/pgdata" ]] || { log "no cluster to stop"; exit 0; }
    bindir="$(cat "$data/bindir")"
    user="$(stat -c %U "$data/pgdata")"
    if [[ "$(id -u)" == 0 && "$user" != root ]]; then
        runuser -u "$user" -- "$bindir/pg_ctl" -D "$data/pgdata" -m fast -w stop >&2 || true
    else
        "$bindir/pg_ctl" -D "$data/pgdata" -m fast -w stop >&2 || true
    fi
    rm -rf "$data"
    exit 0
fi

bindir="$(find_bindir)"
if [[ -z "$bindir" ]]; then
    log "no PostgreSQL server found; installing the Debian package postgresql"
    export DEBIAN_FRONTEND=noninteractive
    if [[ "$(id -u)" != 0 ]]; then
        log "not root: cannot apt-get install postgresql; install it and re-run"
        exit 1
    fi
    apt-get install -y --no-install-recommends postgresql >&2 \
        || { apt-get update >&2 && apt-get install -y --no-install-recommends postgresql >&2; }
    bindir="$(find_bindir)"
    [[ -n "$bindir" ]] || { log "postgresql installed but initdb/pg_ctl not found"; exit 1; }
fi
log "using $bindir"

data="$(mktemp -d "${TMPDIR:-/tmp}/truckloc-pg.XXXXXX")"
echo "$bindir" >"$data/bindir"
chmod 755 "$data"

# PostgreSQL refuses to run as root: use a plain user when we are root.
as_user=()
user="$(id -un)"
if [[ "$(id -u)" == 0 ]]; then
    user=truckloc-pg
    if ! id "$user" >/dev/null 2>&1; then
        useradd --system --no-create-home --shell /usr/sbin/nologin "$user" >&2
    fi
    chown "$user" "$data"
    as_user=(runuser -u "$user" --)
fi

port="$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')"

"${as_user[@]}" "$bindir/initdb" -D "$data/pgdata" -U "$user" --auth=trust -E UTF8 \
    --no-instructions >"$data/initdb.log" 2>&1 || { cat "$data/initdb.log" >&2; exit 1; }
"${as_user[@]}" "$bindir/pg_ctl" -D "$data/pgdata" -l "$data/server.log" -w -t 60 \
    -o "-c listen_addresses=127.0.0.1 -p $port -k $data -c fsync=off" start >&2 \
    || { cat "$data/server.log" >&2; exit 1; }
"${as_user[@]}" "$bindir/createdb" -h 127.0.0.1 -p "$port" -U "$user" truckloc_test >&2

url="postgresql+psycopg://$user@127.0.0.1:$port/truckloc_test"
log "PostgreSQL running at $url (data in $data)"
echo "export TRUCKLOC_TEST_PG_URL='$url'"
echo "export TRUCKLOC_TEST_PG_DATA='$data'"
