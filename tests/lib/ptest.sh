# ptest.sh - TAP helpers for shell tests (sourced).
pt_n=0
pt_fail=0
ok() { pt_n=$((pt_n + 1)); echo "ok $pt_n - $*"; }
not_ok() { pt_n=$((pt_n + 1)); pt_fail=$((pt_fail + 1)); echo "not ok $pt_n - $*"; }
skip_all() { echo "1..0 # SKIP $*"; exit 0; }
check() { # check DESCRIPTION COMMAND...
	d=$1; shift
	if "$@"; then ok "$d"; else not_ok "$d"; fi
}
done_testing() { echo "1..$pt_n"; [ "$pt_fail" -eq 0 ]; }
