#!/bin/sh
# The soak of teams with both of 0.7's additions at once, coordination by assignment and maps of their own merged
# within 10 m: 2026-12-25-teams/soak.sh's 50 worlds, planners, teams and time limit, with those options.
# Usage: soak.sh BIN (the installed tools' folder) SCRATCH, from here.
set -e
sh ../2026-12-25-teams/soak.sh "$1" "$2" --coordination assignment --comm-range 10
