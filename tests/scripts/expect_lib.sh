# Shared by the script tests: fail MESSAGE, and expect_exit CODE LOGFILE COMMAND... (runs COMMAND,
# requires exit status CODE, keeps its output in LOGFILE and shows it on a mismatch).
fail() { echo "FAIL: $*" >&2; exit 1; }
expect_exit() {
  local want="$1" log="$2"
  shift 2
  local rc=0
  "$@" >"$log" 2>&1 || rc=$?
  [ "$rc" -eq "$want" ] || { cat "$log" >&2; fail "'$*' exited $rc, expected $want"; }
}
