#!/bin/sh
# The table and coverage plot of run.sh's logs, of the teams that ran: each log's database (ompl_benchmark_statistics,
# in a scratch folder), then benchmarks/python/team_table.py. Usage: tables.sh, from this folder.
set -e
DB=$(mktemp -d)
trap 'rm -rf "$DB"' EXIT
labels=""
for log in willow-full/robots*/willow-full.log.gz; do
    team=$(basename "$(dirname "$log")")
    gunzip -c "$log" > "$DB/$team.log"
    ompl_benchmark_statistics "$DB/$team.log" -d "$DB/$team.db" > /dev/null
    case $team in  # robotsN[_10m|_assignment]: the team's label for team_table.py
        robots1) label=1 ;;
        *_10m) label=${team#robots}; label=${label%_10m}/reduce_utility/10 ;;
        *_assignment) label=${team#robots}; label=${label%_assignment}/assignment ;;
        *) label=${team#robots}/reduce_utility ;;
    esac
    labels="$labels $label=$team.db"
done
here=$(pwd)
# shellcheck disable=SC2086 # one word per team
(cd "$DB" && /usr/bin/python3 "$here/../../python/team_table.py" --plot "$here/willow-full.png" $labels) > willow-full.md
