# small.inc - sourced by sourcing.pave (not a test itself)
T = load small.csv
echo loaded beside this file: a relative name falls back to the script's folder
