#!/bin/sh
# stale.sh - issue 14 through a real terminal, at 120x40 and at 80x24: two
# and three curves plotted together all have cells on the screen (their
# marker, or & where they meet), and after `edit V ...` the object list
# marks the response stale until `update` refreshes it with new numbers.
. "$top_srcdir/tests/tmux/lib.sh"

# cells of the plot pane (rows above the object list) holding c
cells() { screen "$1" | head -n "$2" | tr -cd "$3" | wc -c; }

for size in 120x40 80x24; do
	w=${size%x*} h=${size#*x} t=s$w
	start $t "$w" "$h"
	ready $t
	type_line $t "S = road route=B"
	type_line $t "V = vehicle data/vehicles/vehicle_b.veh"
	type_line $t "R = response V road=S speed=48km/h output=body.acc"
	type_line $t "V2 = vehicle data/vehicles/vehicle_b.veh"
	type_line $t "edit V2 c1=1600"
	type_line $t "R2 = response V2 road=S speed=48km/h output=body.acc"
	type_line $t "plot R R2"
	wait_for $t "+ R2" && ok "$size: plot R R2: both in the legend" || not_ok "$size: legend"
	rows=$((h * 2 / 3))
	n1=$(cells $t $rows '*&') n2=$(cells $t $rows '+&')
	[ "$n1" -gt 3 ] && [ "$n2" -gt 3 ] && ok "$size: R ($n1 cells * or &) and R2 ($n2 cells + or &) on the screen" ||
		not_ok "$size: R $n1, R2 $n2 cells"
	type_line $t "V3 = vehicle data/vehicles/vehicle_b.veh"
	type_line $t "edit V3 c1=1200"
	type_line $t "R3 = response V3 road=S speed=48km/h output=body.acc"
	type_line $t "plot R R2 R3"
	wait_for $t "o R3" && ok "$size: three curves in the legend" || not_ok "$size: legend of three"
	n3=$(cells $t $rows 'o&')
	[ "$n3" -gt 3 ] && ok "$size: R3 has $n3 cells (o or &)" || not_ok "$size: R3 $n3 cells"

	# print at a prompt: the current digits and the unit (issue 14)
	type_line $t "r = rms R"
	type_line $t "print r.rms"
	wait_for $t "x0.660185 m/s2 " && ok "$size: print r.rms at the prompt: 6 digits and the unit" ||
		not_ok "$size: print r.rms"
	type_line $t "delete r"
	type_line $t "edit V c1=2000"
	wait_for $t "zeta 0.559" && ok "$size: edit V" || not_ok "$size: edit V"
	screen $t | grep -q "R  *(stale)" && ok "$size: the object list marks R stale" ||
		{ not_ok "$size: R not marked stale"; screen $t | sed 's/^/# /'; }
	screen $t | grep -q "R2  *(stale)" && not_ok "$size: R2 (of V2, not made from V) marked stale" ||
		ok "$size: R2, made from V2, is not stale"
	type_line $t "update"
	wait_for $t "R: response body.acc of V on S at 13.3333 m/s, 2 inputs, rms 0.6907" && ok "$size: update re-runs R: new numbers" || not_ok "$size: update"
	screen $t | grep -q "R  *(stale)" && not_ok "$size: R still stale" ||
		ok "$size: and R is no longer stale"
	# set autoupdate on: the next edit refreshes R by itself
	type_line $t "set autoupdate on"
	type_line $t "edit V c1=1000"
	wait_for $t "R: response body.acc of V on S at 13.3333 m/s, 2 inputs, rms 0.6548" &&
		! screen $t | grep -q "R  *(stale)" && ok "$size: autoupdate: R follows the edit" ||
		not_ok "$size: autoupdate"
	tm kill-session -t $t
done
done_testing
