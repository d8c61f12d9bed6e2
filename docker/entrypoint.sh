#!/usr/bin/env bash
# The container's entrypoint (also runs outside one: tests/deploy/ runs it from a build tree).
#   entrypoint.sh [sherlockd [args...]]   the supervised daemon (the default command)
#   entrypoint.sh sherlock args...        the CLI, e.g. `sherlock status`
#   entrypoint.sh other-command args...   run as it is
# Environment (the image sets the first three):
#   SHERLOCK_CONFIG_DIR  config folder: sherlockd.yaml, pipelines/, robots/, dds/, ...
#   SHERLOCK_STATE_DIR   writable folder; the belief state persists in its belief/ subfolder
#   SHERLOCK_DAEMON_CONFIG  sherlockd's YAML (default: $SHERLOCK_CONFIG_DIR/sherlockd.yaml)
#   SHERLOCK_BIN_DIR     where sherlockd and sherlock are (default: beside this script)
#   SHERLOCK_DDS_PROFILE a file name under $SHERLOCK_CONFIG_DIR/dds/ without .xml: loopback
#                        (default), unicast-peers (with SHERLOCK_DDS_INTERFACE and
#                        SHERLOCK_DDS_PEER), secure; SHERLOCK_DDS_CONFIG (a path) wins over it
#   SHERLOCK_DDS_DOMAIN  DDS domain (default 0)
set -euo pipefail

fail() { echo "sherlock-entrypoint: $*" >&2; exit 2; }

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
bin_dir="${SHERLOCK_BIN_DIR:-$here}"
config_dir="${SHERLOCK_CONFIG_DIR:-/opt/sherlock/share/sherlock/config}"
state_dir="${SHERLOCK_STATE_DIR:-/var/lib/sherlock}"
export SHERLOCK_CONFIG_DIR="$config_dir"

[[ -d "$config_dir" ]] || fail "config folder '$config_dir' (SHERLOCK_CONFIG_DIR) does not exist"
if [[ -z "${SHERLOCK_DDS_CONFIG:-}" ]]; then
  profile="${SHERLOCK_DDS_PROFILE:-loopback}"
  SHERLOCK_DDS_CONFIG="$config_dir/dds/$profile.xml"
  [[ -f "$SHERLOCK_DDS_CONFIG" ]] ||
    fail "DDS profile '$profile' (SHERLOCK_DDS_PROFILE): no file $SHERLOCK_DDS_CONFIG"
fi
[[ -f "$SHERLOCK_DDS_CONFIG" ]] || fail "DDS config '$SHERLOCK_DDS_CONFIG' does not exist"
export SHERLOCK_DDS_CONFIG
if [[ "$SHERLOCK_DDS_CONFIG" == */unicast-peers.xml ]]; then
  [[ -n "${SHERLOCK_DDS_INTERFACE:-}" && -n "${SHERLOCK_DDS_PEER:-}" ]] ||
    fail "the unicast-peers DDS profile needs SHERLOCK_DDS_INTERFACE and SHERLOCK_DDS_PEER"
fi

command="${1:-sherlockd}"
shift || true
case "$command" in
  sherlockd)
    config="${SHERLOCK_DAEMON_CONFIG:-$config_dir/sherlockd.yaml}"
    [[ -f "$config" ]] || fail "no daemon config: $config (SHERLOCK_DAEMON_CONFIG)"
    mkdir -p "$state_dir/belief" || fail "state folder '$state_dir' (SHERLOCK_STATE_DIR) is not writable"
    [[ -w "$state_dir/belief" ]] || fail "state folder '$state_dir/belief' is not writable"
    domain_args=()
    [[ -n "${SHERLOCK_DDS_DOMAIN:-}" ]] && domain_args=(--domain "$SHERLOCK_DDS_DOMAIN")
    exec "$bin_dir/sherlockd" --supervise --config "$config" \
      --persistence-dir "$state_dir/belief" "${domain_args[@]}" "$@"
    ;;
  sherlock) exec "$bin_dir/sherlock" "$@" ;;
  *) exec "$command" "$@" ;;
esac
